#!/usr/bin/env bash
# Mutation testing of the engine's core: the key, dirty reasons, the store and status.
#
#   scripts/mutants.sh                      # every file below
#   scripts/mutants.sh src/engine/store/blobs.rs   # just these files
#   MUTANTS_ARGS="--re Blobs::get --baseline skip" scripts/mutants.sh src/engine/store/blobs.rs
#
# Runs `cargo mutants` (installed with `cargo install cargo-mutants` if missing) with the
# release test command the project uses, in place (no copy of the 1 GB target dir), so do
# not edit the tree while it runs. Results land in mutants.out/ (caught.txt, missed.txt,
# timeout.txt, unviable.txt). A missed mutant is a test to write.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! cargo mutants --version >/dev/null 2>&1; then
    echo "cargo-mutants not found; installing it" >&2
    cargo install --locked cargo-mutants
fi

files=("$@")
if [ ${#files[@]} -eq 0 ]; then
    files=(src/engine/key.rs src/engine/dirty.rs src/engine/store/*.rs src/engine/status.rs)
fi
args=()
for f in "${files[@]}"; do
    args+=(--file "$f")
done

# --in-place: reuse target/ (a fresh copy rebuilds everything for every run).
# The timeout catches mutants that make a run loop (a hang is reported as "timeout").
# -C --release: build and test in release, as `cargo test --release` (the project's test command).
exec cargo mutants --in-place -C --release --timeout 600 "${args[@]}" ${MUTANTS_ARGS:-}
