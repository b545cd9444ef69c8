#!/usr/bin/env bash
# Compare the sampler's design with scipy (LHS random-cd, scrambled Sobol, best of 20 random
# LHS) and SMT (LHS ese) at n = 30, 100, 300, 1000 (or the sizes given as arguments) on
# continuous phi_p (p = 50), minimum distance, centred L2 discrepancy, the Latin property and
# the mixed criterion. Creates a virtual environment under target/ and pip installs numpy,
# scipy and smt into it. Not part of CI.
set -euo pipefail
cd "$(dirname "$0")/.."
sizes=("${@:-30 100 300 1000}")
read -r -a sizes <<<"${sizes[*]}"
venv=target/bench-venv
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
fi
"$venv/bin/pip" install -q numpy scipy smt
cargo build --release --example export_unit_points
out=target/bench-sampler
mkdir -p "$out"
for n in "${sizes[@]}"; do
    ./target/release/examples/export_unit_points "$n" 1 "$out/ours-$n.csv"
done
"$venv/bin/python" scripts/bench_sampler.py "$out" "${sizes[@]}"
