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

}  // namespace

BENCHMARK_MAIN();
