#!/usr/bin/env python3
"""Merges the JSON lines of fsci-transfer-bench (one per case and thread
count) with those of fsci-dealii-coupling-bench (one per case, single
thread), writes results/bench/transfer.jsonl and prints the table and the
targets of DESIGN.md "Numbers that matter" (printed, never asserted).

Usage: merge_results.py TRANSFER_LINES DEALII_LINES OUTPUT MACHINE
"""
import json
import sys

# Keys that issue 2 requires in every record.
REQUIRED_KEYS = [
    "case", "dim", "n_solid", "n_fluid", "threads", "candidates", "pairs",
    "us_per_pair", "assembly_s", "apply_ns_per_nnz", "floor_ns_per_nnz",
    "dealii_q2_s", "dealii_q3_s", "dealii_missed_nnz_q2",
]


def read_lines(path):
    with open(path) as stream:
        return [json.loads(line) for line in stream if line.strip()]


def merge(transfer_records, dealii_records, machine):
    dealii_by_case = {record["case"]: record for record in dealii_records}
    merged = []
    for record in transfer_records:
        peer = dealii_by_case.get(record["case"])
        if peer is None:
            sys.exit(f"merge_results.py: no deal.II record for case {record['case']}")
        combined = dict(record)
        combined.update({key: value for key, value in peer.items() if key != "case"})
        combined["machine"] = machine
        missing = [key for key in REQUIRED_KEYS if key not in combined]
        if missing:
            sys.exit(f"merge_results.py: case {record['case']} lacks {', '.join(missing)}")
        merged.append(combined)
    return merged


def cell(value, digits):
    if value is None:
        return "n/a"
    if isinstance(value, float):
        return f"{value:.{digits}f}"
    return str(value)


COLUMNS = [
    # header, key, decimals
    ("case", "case", 0), ("n_solid", "n_solid", 0), ("n_fluid", "n_fluid", 0),
    ("thr", "threads", 0), ("candidates", "candidates", 0), ("pairs", "pairs", 0),
    ("assembly_s", "assembly_s", 3), ("us/pair", "us_per_pair", 3),
    ("us/pair(tot)", "us_per_pair_total", 3), ("speedup", "speedup_vs_1_thread", 2),
    ("cpu/wall", "cpu_per_wall", 2), ("load", "load_average", 1),
    ("apply_ns/nnz", "apply_ns_per_nnz", 3), ("floor_ns/nnz", "floor_ns_per_nnz", 3),
    ("apply/floor", "apply_over_floor", 2), ("dII_sp_q2_s", "dealii_sparsity_q2_s", 3),
    ("dII_q2_s", "dealii_q2_s", 3), ("dII_q3_s", "dealii_q3_s", 3),
    ("missed_q2", "dealii_missed_nnz_q2", 0), ("missed_q3", "dealii_missed_nnz_q3", 0),
]


def print_table(records):
    rows = [[header for header, _, _ in COLUMNS]]
    for record in records:
        rows.append([cell(record.get(key), digits) for _, key, digits in COLUMNS])
    widths = [max(len(row[i]) for row in rows) for i in range(len(COLUMNS))]
    for index, row in enumerate(rows):
        print("  ".join(text.rjust(width) for text, width in zip(row, widths)))
        if index == 0:
            print("  ".join("-" * width for width in widths))


def print_targets(records):
    def verdict(met):
        return "met" if met else "NOT met"

    print("\nTargets (DESIGN.md, printed, not asserted):")
    one_thread = {r["case"]: r for r in records if r["threads"] == 1}
    two_threads = {r["case"]: r for r in records if r["threads"] == 2}
    for case, record in one_thread.items():
        print(f"  {case} (load {record['load_average']:.1f} on {record['machine'].split(', ')[1]}):")
        us = record["us_per_pair"]
        print(f"    us_per_pair <= 1.0 on one thread: {us:.3f} -> {verdict(us <= 1.0)}"
              f"  [total assembly / pairs: {record['us_per_pair_total']:.3f} wall,"
              f" {record['us_per_pair_total_cpu']:.3f} cpu]")
        exact, peer = record["assembly_s"], record["dealii_q2_s"]
        exact_cpu, peer_cpu = record["assembly_cpu_s"], record["dealii_q2_cpu_s"]
        print(f"    exact assembly <= deal.II QGaussSimplex(2) coupling (both 1 thread):"
              f" {exact:.3f} s vs {peer:.3f} s wall -> {verdict(exact <= peer)};"
              f" {exact_cpu:.3f} s vs {peer_cpu:.3f} s cpu -> {verdict(exact_cpu <= peer_cpu)}"
              f"  [deal.II's sparsity pattern comes on top: {record['dealii_sparsity_q2_s']:.3f} s]")
        ratio = record["apply_ns_per_nnz"] / record["floor_ns_per_nnz"]
        print(f"    apply <= 1.5 x SpMV floor: {record['apply_ns_per_nnz']:.3f} vs"
              f" {record['floor_ns_per_nnz']:.3f} ns/nnz, ratio {ratio:.2f} -> {verdict(ratio <= 1.5)}")
        if case in two_threads:
            two = two_threads[case]
            speedup = two["speedup_vs_1_thread"]
            print(f"    2 threads >= 1.7x faster than 1: {speedup:.2f}x -> {verdict(speedup >= 1.7)}"
                  f"  [narrow phase alone {two['narrow_phase_speedup_vs_1_thread']:.2f}x;"
                  f" the 2-thread run had {two['cpu_per_wall']:.2f} CPUs per wall second,"
                  f" load {two['load_average']:.1f}]")


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    transfer_path, dealii_path, output_path, machine = sys.argv[1:]
    records = merge(read_lines(transfer_path), read_lines(dealii_path), machine)
    with open(output_path, "w") as stream:
        for record in records:
            stream.write(json.dumps(record) + "\n")
    print_table(records)
    print_targets(records)
    print(f"\nwritten: {output_path}")


if __name__ == "__main__":
    main()
