#!/usr/bin/env bash
# The coupled benchmark behind `make bench`:
#   coupler/bench/run_bench.sh <build_dir> [--smoke]
# runs coupled_bench.py (fictitiousDomainFoam + fsci-coupled-solid on the elastic layer in
# Couette flow, 2D about 5e4 and 3D about 1.8e5 fluid cells, every acceleration scheme, files
# and MPI ports) and writes results/bench/coupled.jsonl (--smoke: one tiny run into
# results/bench/coupled-smoke.jsonl, the check that the benchmark itself works).
set -euo pipefail

if [[ $# -lt 1 ]]; then
  echo "usage: $0 <build_dir> [--smoke]" >&2
  exit 2
fi
script_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo_root=$(cd "$script_dir/../.." && pwd)
FSCI_BUILD_DIR=$(cd "$1" && pwd)
export FSCI_BUILD_DIR
shift
output=$repo_root/results/bench/coupled.jsonl
[[ "${1:-}" == "--smoke" ]] && output=$repo_root/results/bench/coupled-smoke.jsonl
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

machine="$(lscpu | sed -n 's/^Model name: *//p' | head -n 1), $(nproc) cores"
echo "machine: $machine, load $(cut -d ' ' -f 1 /proc/loadavg) at start"
"$repo_root/.venv/bin/python" "$script_dir/coupled_bench.py" --build-dir "$FSCI_BUILD_DIR" \
  --output "$output" --scratch "$scratch" --machine "$machine" "$@"
echo "wrote $output"
