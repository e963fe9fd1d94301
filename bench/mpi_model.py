#!/usr/bin/env python3
"""A model, labelled as one, of `mpirun -np N hyperslice slice` at plate 4 (w = 2.9) on the
bench's 800,000-site file, projected to 2 .. 4096 ranks (docs/DESIGN.md, "Virtual processors on
ranks"; README, "Beyond one machine").

Inputs, all measured here:
  deal.json    build/bench/hs_bench_deal --benchmark_filter=BM_DealScaling --benchmark_format=json
               (the run's own deal computed for every rank count: cut imbalance, ghost share)
  one.json     hyperslice slice FILE --offset 2.9 --backend serial --repeat 21 --json
  two.json     mpirun -np 2 hyperslice slice FILE --offset 2.9 --backend serial --repeat 21 --json

Model of one slice with N ranks, each on one core:
  slice_N   = c_slice * (cut / N) * (1 + ghost_share_N) * imbalance_N
              (c_slice: a rank's slice time per tetrahedron it cuts, own or ghost, from two.json)
  piece_N   = c_piece * (cut / N) * imbalance_N            (taking and packing its piece)
  gather_N  = latency * log2(N) + bytes / bandwidth        (MPI_Gatherv of every piece to rank 0;
              latency and bandwidth from two.json's rank 0 exchange of rank 1's piece)
  merge     = c_merge * cut                                (rank 0 merges serially)
The total is their sum; the speedup is one.json's time over it. Prints a table.
"""
import json
import math
import sys


def load_lines(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def main(argv):
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    deal = json.load(open(argv[1]))["benchmarks"]
    one = load_lines(argv[2])[0]
    two = load_lines(argv[3])[0]
    cut = one["active_tets"]
    t_one = one["ms"]
    ranks = two["ranks"]
    # A rank of two slices its own cut tetrahedra and the cut ghosts: their count is the share's
    # cut, which the figures give as own only; the ghosts' cut is taken in proportion to the
    # share's ghost tetrahedra.
    c_slice = sum(r["slice_ms"] / (r["cut_tets"] * (1.0 + r["ghost_tets"] / r["own_tets"])) for r in ranks) / len(ranks)
    c_piece = sum(r["piece_ms"] / r["cut_tets"] for r in ranks) / len(ranks)
    bytes_per_cut = sum(r["bytes"] for r in ranks) / cut
    # Rank 0's wait for rank 1's piece: the gather of one piece, latency and transfer.
    exchange = ranks[0]["exchange_ms"]
    bandwidth = ranks[1]["bytes"] / max(exchange, 1e-6)  # bytes per ms, latency folded in
    merge = ranks[0].get("merge_ms", max(two["ms"] - max(r["slice_ms"] + r["piece_ms"] for r in ranks) - exchange, 0.0))
    c_merge = merge / cut
    print("MODEL (not a measurement): plate 4 of the 800k file, one core per rank")
    print(f"measured: one process {t_one:.2f} ms for {cut} cut tetrahedra; with 2 ranks {two['ms']:.2f} ms;")
    print(f"  per cut tetrahedron: a rank's slice {1e6 * c_slice:.0f} ns (own or ghost), its piece {1e6 * c_piece:.0f} ns,")
    print(f"  rank 0's merge {1e6 * c_merge:.0f} ns; {bytes_per_cut:.0f} bytes sent per cut tetrahedron, "
          f"gathered at {bandwidth / 1e3:.2f} MB/ms")
    print(f"{'ranks':>6} {'chunk':>6} {'plate-4 imbalance':>17} {'ghosts':>7} {'slice ms':>9} {'piece ms':>9} "
          f"{'gather ms':>9} {'merge ms':>8} {'total ms':>9} {'speedup':>8}")
    latency = 0.02  # ms per tree level of the gather: an assumption, small beside the transfer here
    for b in deal:
        n = int(b["name"].split("/")[1])
        imb, ghosts = b["plate4_imbalance"], b["ghost_share"]
        s = c_slice * cut / n * (1.0 + ghosts) * imb
        p = c_piece * cut / n * imb
        g = latency * math.log2(n) + bytes_per_cut * cut / bandwidth
        total = s + p + g + c_merge * cut
        print(f"{n:>6} {int(b['chunk']):>6} {imb:>17.2f} {ghosts:>7.2f} {s:>9.2f} {p:>9.2f} {g:>9.2f} "
              f"{c_merge * cut:>8.2f} {total:>9.2f} {t_one / total:>7.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
