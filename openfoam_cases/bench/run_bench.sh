#!/usr/bin/env bash
# The fluid benchmark behind `make bench`:
#   openfoam_cases/bench/run_bench.sh <build_dir>
# runs fluid_bench.py (fictitiousDomainFoam with a fixed and a moving
# immersed cylinder against Debian's pimpleFoam on the same 200 x 100 mesh)
# with the project's OpenFOAM environment (the library and solver of
# <build_dir>/openfoam), writes results/bench/fluid.jsonl and prints the
# table and the targets. About 1 minute on the 2-core development machine.
set -euo pipefail

if [[ $# -ne 1 ]]; then
  echo "usage: $0 <build_dir>" >&2
  exit 2
fi
script_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo_root=$(cd "$script_dir/../.." && pwd)
FSCI_BUILD_DIR=$(cd "$1" && pwd)
export FSCI_BUILD_DIR
# shellcheck source=../../scripts/openfoam-env.sh
source "$repo_root/scripts/openfoam-env.sh"

machine="$(lscpu | sed -n 's/^Model name: *//p' | head -n 1), $(nproc) cores"
echo "machine: $machine, load $(cut -d ' ' -f 1 /proc/loadavg) at start"
"$repo_root/.venv/bin/python" "$script_dir/fluid_bench.py" \
  --machine "$machine" --output "$repo_root/results/bench/fluid.jsonl"
