#!/usr/bin/env bash
# Times `dag run` on the synthetic 1,000 x 7 command study (7,001 `touch out` jobs) the way
# facts.md "Peer figures" timed Snakemake/ninja/DVC: first full run, no-op rerun (median of
# 3), one design changed. If `ninja` is on PATH, the same chain is timed with ninja too.
# Usage: scripts/compare-engines.sh [designs]   (default 1000; run from the repository root)
set -euo pipefail
designs=${1:-1000}
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d /tmp/dag-compare-XXXXXX)
trap 'rm -rf "$work"' EXIT
cargo build --release --quiet --bin dag --manifest-path "$root/Cargo.toml"
dag="${CARGO_TARGET_DIR:-$root/target}/release/dag"
graph="$work/study.toml"
sed "s/d = { range = \[0, 1000\] }/d = { range = [0, $designs] }/" \
  "$root/graphs/synthetic-1000x7-command.toml" > "$graph"
nodes=$((designs * 7 + 1))

secs() { local t0 t1; t0=$(date +%s.%N); "$@" > /dev/null; t1=$(date +%s.%N); echo "$t1 - $t0" | bc; }
median3() { printf '%s\n' "$@" | sort -g | sed -n 2p; }

cold=$(secs "$dag" run "$graph" --store "$work/cache" --quiet)
n1=$(secs "$dag" run "$graph" --store "$work/cache" --quiet)
n2=$(secs "$dag" run "$graph" --store "$work/cache" --quiet)
n3=$(secs "$dag" run "$graph" --store "$work/cache" --quiet)
printf '\n[[override]]\nmatch = "design-0000/s4"\nparams = { version = 2 }\n' >> "$graph"
one=$(secs "$dag" run "$graph" --store "$work/cache" --quiet)
echo "dag ($nodes command nodes, $(nproc) cores):"
echo "  first full run      $cold s ($(echo "scale=2; $cold * 1000 / $nodes" | bc) ms/node)"
echo "  no-op rerun median  $(median3 "$n1" "$n2" "$n3") s"
echo "  one design changed  $one s"

if command -v ninja > /dev/null; then
  nd="$work/ninja"; mkdir -p "$nd"
  {
    echo "rule touch"
    echo "  command = touch \$out"
    echo "build root: touch"
    for ((d = 0; d < designs; d++)); do
      prev=root
      for s in 1 2 3 4 5 6 7; do
        printf 'build d%04d_s%d: touch %s\n' "$d" "$s" "$prev"
        prev=$(printf 'd%04d_s%d' "$d" "$s")
      done
    done
  } > "$nd/build.ninja"
  ncold=$(cd "$nd" && secs ninja -j "$(nproc)")
  nnoop=$(cd "$nd" && secs ninja -j "$(nproc)")
  echo "ninja: first full run $ncold s, no-op $nnoop s"
fi
