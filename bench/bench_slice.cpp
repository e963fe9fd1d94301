// Slicing throughput with Google Benchmark, on the meshes and hyperplanes of bench/spec.h:
// BM_Slice/<sites>/<plane>/<backend>. Meshes come from the bench cache that `hyperslice
// bench` fills (build/bench-cache), or are meshed here when missing.
//
//   build/bench/hs_bench_slice --benchmark_filter='800000'
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "benchsuite/spec.h"
#include "benchsuite/suite.h"
#include "engine/engine.h"

namespace {

const hs::TetComplex& mesh(const hs::bench::MeshSpec& m) {
  static std::map<std::int64_t, std::unique_ptr<hs::TetComplex>> cache;
  auto& slot = cache[m.sites];
  if (!slot) slot = std::make_unique<hs::TetComplex>(hs::bench::cached_mesh(HS_BENCH_CACHE, m));
  return *slot;
}

void slice(benchmark::State& state, hs::bench::MeshSpec m, hs::bench::PlaneSpec p, hs::Backend b) {
  const hs::TetComplex& c = mesh(m);
  auto e = hs::make_engine(c, {b});
  const hs::Hyperplane h = hs::Hyperplane::make(p.normal, p.offset);
  hs::Surface s;
  e->slice(h, s);
  for (auto _ : state) {
    e->slice(h, s);
    benchmark::DoNotOptimize(s.triangles.data());
  }
  state.counters["tets"] = double(c.num_tets());
  state.counters["active"] = double(s.active_tets.size());
  state.counters["triangles"] = double(s.num_triangles());
  state.counters["Mtets_per_s"] = benchmark::Counter(double(c.num_tets()) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}

const int registered = [] {
  for (const auto& m : hs::bench::meshes(false))
    for (const auto& p : hs::bench::planes())
      for (auto [b, name] : {std::pair{hs::Backend::Serial, "serial"}, std::pair{hs::Backend::OpenCL, "opencl"}})
        benchmark::RegisterBenchmark(("BM_Slice/" + std::to_string(m.sites) + "/" + p.name + "/" + name).c_str(),
                                     [=](benchmark::State& st) { slice(st, m, p, b); })
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
