#!/usr/bin/env bash
# The transfer benchmark behind `make bench`:
#   transfer_lib/bench/run_bench.sh <build_dir>
# builds the two benchmark executables in <build_dir> (configuring it as a
# Release build if it is not configured yet), runs them for the rotated
# tetrahedral cube at 6*16^3, 6*24^3 and 6*32^3 (about 2.5e4, 8e4, 2e5) tets
# on 1 and 2 threads, writes results/bench/transfer.jsonl (one JSON object
# per case and thread count) and prints the table and the targets.
# About 5 minutes on the 2-core development machine.
set -euo pipefail

if [[ $# -ne 1 ]]; then
  echo "usage: $0 <build_dir>" >&2
  exit 2
fi
build_dir=$1
script_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo_root=$(cd "$script_dir/../.." && pwd)

if [[ ! -f "$build_dir/CMakeCache.txt" ]]; then
  cmake -S "$repo_root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
fi
build_type=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build_dir/CMakeCache.txt")
if [[ "$build_type" != "Release" ]]; then
  echo "warning: $build_dir is a '$build_type' build; the figures are meant for Release" >&2
fi
cmake --build "$build_dir" -j2 --target fsci-transfer-bench fsci-dealii-coupling-bench

transfer_bench=$build_dir/transfer_lib/bench/fsci-transfer-bench
dealii_bench=$build_dir/transfer_lib/bench/dealii_peer/fsci-dealii-coupling-bench

output_dir=$repo_root/results/bench
mkdir -p "$output_dir"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

machine="$(lscpu | sed -n 's/^Model name: *//p' | head -n 1), $(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo), load $(cut -d ' ' -f 1 /proc/loadavg) at start"
echo "machine: $machine"

for subdivisions in 16 24 32; do
  echo "== solid ${subdivisions}^3 x 6 tets: transfer_lib on 1 and 2 threads"
  "$transfer_bench" --subdivisions "$subdivisions" --threads 1,2 >>"$scratch/transfer.jsonl"
  echo "== solid ${subdivisions}^3 x 6 tets: deal.II NonMatching coupling, 1 thread"
  "$dealii_bench" --subdivisions "$subdivisions" >>"$scratch/dealii.jsonl"
done

echo
python3 "$script_dir/merge_results.py" "$scratch/transfer.jsonl" "$scratch/dealii.jsonl" \
  "$output_dir/transfer.jsonl" "$machine"
