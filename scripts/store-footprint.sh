#!/usr/bin/env bash
# Store footprint of a 1,000-design study through steps 1-3 (issue 13 item 6): runs
# graphs/steps-1-3-1000.toml (sample, design, booster, position) into a fresh store under
# `/usr/bin/time -v` and reports the store's bytes per design (du), user vs system time and
# wall time. Target: at most 100 KB of store per design, a run dominated by user time.
# Usage: scripts/store-footprint.sh [designs] [dag binary]
#   designs: default 1000; the graph's design count is replaced (run from anywhere)
#   DAG_FOOTPRINT_DIR: where the store goes (default a temp dir under /tmp, removed after)
#   DAG_FOOTPRINT_ARGS: extra `dag run` flags (e.g. "--no-fsync" or "-j 1")
set -euo pipefail
designs=${1:-1000}
root=$(cd "$(dirname "$0")/.." && pwd)
dag=${2:-}
if [ -z "$dag" ]; then
  cargo build --release --quiet --bin dag --manifest-path "$root/Cargo.toml"
  dag="${CARGO_TARGET_DIR:-$root/target}/release/dag"
fi
work=${DAG_FOOTPRINT_DIR:-$(mktemp -d /tmp/dag-footprint-XXXXXX)}
[ -n "${DAG_FOOTPRINT_DIR:-}" ] || trap 'rm -rf "$work"' EXIT
mkdir -p "$work"
graph="$work/study.toml"
sed -e "s/d = { range = \[0, 1000\] }/d = { range = [0, $designs] }/" \
    -e "s/n = \[1000\]/n = [$designs]/" \
    "$root/graphs/steps-1-3-1000.toml" > "$graph"
store="$work/store"
rm -rf "$store"
# shellcheck disable=SC2086
/usr/bin/time -v -o "$work/time.txt" "$dag" run "$graph" --store "$store" --quiet \
  ${DAG_FOOTPRINT_ARGS:-} > "$work/run.txt" 2>&1 || { cat "$work/run.txt"; exit 1; }
field() { sed -n "s/^[[:space:]]*$1: //p" "$work/time.txt"; }
bytes=$(du -sb "$store" | cut -f1)
blobs=$(du -sb "$store/blobs" | cut -f1)
log=$(stat -c %s "$store/actions.log")
files=$(find "$store/blobs" -type f | wc -l)
echo "steps 1-3, $designs designs ($(nproc) cores, $("$dag" --version 2>/dev/null || echo dag))"
echo "  store (du -sb)       $bytes bytes = $((bytes / designs)) bytes/design"
echo "    blobs              $blobs bytes in $files files; actions.log $log bytes"
echo "  store (du, blocks)   $(du -sk "$store" | cut -f1) KiB = $(( $(du -sk "$store" | cut -f1) * 1024 / designs )) bytes/design on disk"
echo "  user time            $(field 'User time (seconds)') s"
echo "  system time          $(field 'System time (seconds)') s"
echo "  wall time            $(field 'Elapsed (wall clock) time (h:mm:ss or m:ss)')"
echo "  max RSS              $(field 'Maximum resident set size (kbytes)') KiB"
echo "  file system outputs  $(field 'File system outputs') blocks"
