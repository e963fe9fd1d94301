// The tetrahedra dealt out to ranks (cluster/deal.h) on the bench's meshes: for each deal (arg
// 0: ranks; arg 1: the round robin's chunk, 0 for one compact block per rank) the work that the
// eight plate offsets and the oblique plane give each rank, as the largest share over the mean
// (worst and mean over the planes), and the ghost layer each rank holds besides its own
// tetrahedra, as a share of them (largest over the ranks). Counters only: the time is that of
// the counting. `build/bench/hs_bench_deal` (the 800k mesh from the bench's cache, made once).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "benchsuite/spec.h"
#include "benchsuite/suite.h"
#include "cluster/deal.h"
#include "complex/device_form.h"

namespace {

struct Mesh {
  hs::TetComplex complex;
  std::vector<std::uint32_t> glue;
  hs::DeviceArrays arrays;
};

const Mesh& mesh() {
  static Mesh m = [] {
    Mesh x;
    x.complex = hs::bench::cached_mesh(HS_BENCH_CACHE, hs::bench::MeshSpec{800000, 1});
    x.glue = hs::pack_gluings(x.complex);
    x.arrays.vertices = x.complex.num_vertices();
    x.arrays.tets = x.complex.num_tets();
    x.arrays.position = x.complex.position.data();
    x.arrays.tet_vertices = x.complex.tet_vertices.data();
    x.arrays.glue = x.glue.data();
    return x;
  }();
  return m;
}

void BM_Deal(benchmark::State& state) {
  const Mesh& m = mesh();
  const int ranks = static_cast<int>(state.range(0));
  const std::int64_t chunk = state.range(1);
  const hs::Deal deal = chunk > 0 ? hs::deal_round_robin(m.arrays.tets, ranks, chunk) : hs::deal_blocks(m.arrays.tets, ranks);
  std::vector<hs::Hyperplane> planes;
  for (int k = 0; k < 8; ++k) planes.push_back(hs::Hyperplane::make(glm::dvec4(0, 0, 0, 1), 0.1 + 6.5 * k / 7.0));
  planes.push_back(hs::Hyperplane::make(glm::dvec4(1, 1, 0, 1), 2.0));
  double worst = 0, mean = 0, halo = 0;
  for (auto _ : state) {
    worst = mean = 0;
    for (const hs::Hyperplane& h : planes) {
      const double x = hs::imbalance(hs::cut_per_rank(m.arrays, deal, h));
      worst = std::max(worst, x);
      mean += x / double(planes.size());
    }
    const std::vector<std::int64_t> ghosts = hs::ghosts_per_rank(m.arrays, deal);
    halo = 0;
    for (int r = 0; r < ranks; ++r) halo = std::max(halo, double(ghosts[r]) / double(std::max<std::int64_t>(1, deal.tets_of(r))));
  }
  state.counters["work_worst"] = worst;
  state.counters["work_mean"] = mean;
  state.counters["ghost_share"] = halo;
  state.counters["tets"] = double(m.arrays.tets);
}
BENCHMARK(BM_Deal)
    ->ArgsProduct({{2, 4, 8, 16}, {0, 512, 4096, 32768}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// The run's own deal (default_chunk) at 2 .. 4096 ranks (arg 0), computed without running them:
// the cut imbalance (largest over the mean) on the bench's planes (the eight plate offsets and
// the oblique one) and over the 100 offsets of the bench's sweep (-7 .. 7 along w; worst over
// all offsets, and over those that cut at least 100 tetrahedra per rank on average), the
// mean cut tetrahedra per rank and the imbalance at plate 4 (w = 2.9), and the ghost layer as a share of a
// rank's own tetrahedra (exact to 64 ranks, else the largest of 16 ranks spread over the
// deal). The inputs of bench/mpi_model.py.
void BM_DealScaling(benchmark::State& state) {
  const Mesh& m = mesh();
  const int ranks = static_cast<int>(state.range(0));
  const hs::Deal deal = hs::deal_round_robin(m.arrays.tets, ranks);
  std::vector<hs::Hyperplane> planes;
  for (int k = 0; k < 8; ++k) planes.push_back(hs::Hyperplane::make(glm::dvec4(0, 0, 0, 1), 0.1 + 6.5 * k / 7.0));
  planes.push_back(hs::Hyperplane::make(glm::dvec4(1, 1, 0, 1), 2.0));
  std::vector<double> offsets;
  for (int k = 0; k < 100; ++k) offsets.push_back(-7.0 + 14.0 * k / 99.0);
  double planes_worst = 0, sweep_worst = 0, sweep_worst_large = 0, plate4_mean = 0, plate4 = 0, halo = 0;
  for (auto _ : state) {
    planes_worst = 0;
    for (const hs::Hyperplane& h : planes) planes_worst = std::max(planes_worst, hs::imbalance(hs::cut_per_rank(m.arrays, deal, h)));
    const std::vector<std::int64_t> at_plate4 = hs::cut_per_rank(m.arrays, deal, hs::Hyperplane::make(glm::dvec4(0, 0, 0, 1), 2.9));
    plate4_mean = 0;
    for (const std::int64_t x : at_plate4) plate4_mean += double(x) / ranks;
    plate4 = hs::imbalance(at_plate4);
    sweep_worst = sweep_worst_large = 0;
    for (const std::vector<std::int64_t>& cut : hs::cut_per_rank_sweep(m.arrays, deal, glm::dvec4(0, 0, 0, 1), offsets)) {
      std::int64_t total = 0;
      for (const std::int64_t x : cut) total += x;
      const double x = hs::imbalance(cut);
      sweep_worst = std::max(sweep_worst, x);
      if (total >= 100 * std::int64_t(ranks)) sweep_worst_large = std::max(sweep_worst_large, x);
    }
    halo = 0;
    if (ranks <= 64) {
      const std::vector<std::int64_t> ghosts = hs::ghosts_per_rank(m.arrays, deal);
      for (int r = 0; r < ranks; ++r) halo = std::max(halo, double(ghosts[r]) / double(std::max<std::int64_t>(1, deal.tets_of(r))));
    } else {
      for (int s = 0; s < 16; ++s) {
        const int r = static_cast<int>(std::int64_t(s) * ranks / 16);
        halo = std::max(halo, double(hs::ghosts_of_rank(m.arrays, deal, r)) / double(std::max<std::int64_t>(1, deal.tets_of(r))));
      }
    }
  }
  state.counters["chunk"] = double(deal.chunk);
  state.counters["tets_per_rank"] = double(m.arrays.tets) / ranks;
  state.counters["planes_worst"] = planes_worst;
  state.counters["sweep_worst"] = sweep_worst;
  state.counters["sweep_worst_large"] = sweep_worst_large;
  state.counters["plate4_cut_per_rank"] = plate4_mean;
  state.counters["plate4_imbalance"] = plate4;
  state.counters["ghost_share"] = halo;
}
BENCHMARK(BM_DealScaling)
    ->RangeMultiplier(2)
    ->Range(2, 4096)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
