// Slicing throughput with Google Benchmark, on the meshes and hyperplanes of bench/spec.h:
// BM_Slice/<sites>/<plane>/<backend>. Meshes come from the bench cache that `hyperslice
// bench` fills (build/bench-cache), or are meshed here when missing.
//
//   build/bench/hs_bench_slice --benchmark_filter='800000'
//
// And the topology timeline along w: BM_CriticalPoints/<sites>/<backend> (the lower links of
// every vertex, the star already resident), BM_SectionShape/<sites> (the topology of the
// plate-4 section, components and genus) and BM_Timeline/<sites>/<backend> (all of it).
//
// And the self-check: BM_SelfCheck/<sites>/<backend> (the tree, the walk, the exact tests and
// the weld; the program already built), with the candidate and intersecting pairs and the
// tree's bytes as counters.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "benchsuite/spec.h"
#include "benchsuite/suite.h"
#include "engine/critical.h"
#include "engine/engine.h"
#include "topology/selfcheck.h"
#include "topology/timeline.h"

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

void critical_points(benchmark::State& state, hs::bench::MeshSpec m, hs::Backend b) {
  auto e = hs::make_engine(mesh(m), {b});
  const hs::Hyperplane h = hs::Hyperplane::make({0, 0, 0, 1}, 0.0);
  std::size_t n = hs::find_critical_points(*e, h).size();  // builds the star and the program
  for (auto _ : state) n = hs::find_critical_points(*e, h).size();
  state.counters["vertices"] = double(mesh(m).num_vertices());
  state.counters["critical"] = double(n);
}

void section_shape(benchmark::State& state, hs::bench::MeshSpec m) {
  auto e = hs::make_engine(mesh(m), {hs::Backend::Serial});
  hs::Surface s;
  e->slice(hs::Hyperplane::make({0, 0, 0, 1}, 2.9), s);
  for (auto _ : state) benchmark::DoNotOptimize(hs::section_shape(s).euler);
  state.counters["triangles"] = double(s.num_triangles());
}

void timeline(benchmark::State& state, hs::bench::MeshSpec m, hs::Backend b) {
  auto e = hs::make_engine(mesh(m), {b});
  const hs::Hyperplane h = hs::Hyperplane::make({0, 0, 0, 1}, 0.0);
  hs::Timeline tl = hs::compute_timeline(*e, h);
  for (auto _ : state) tl = hs::compute_timeline(*e, h);
  state.counters["critical"] = double(tl.critical.size());
  state.counters["slices"] = double(tl.intervals.size() - 2);
  state.counters["critical_ms"] = tl.critical_ms;
  state.counters["slices_ms"] = tl.slices_ms;
}

void selfcheck(benchmark::State& state, hs::bench::MeshSpec m, hs::Backend b) {
  auto e = hs::make_engine(mesh(m), {b});
  hs::SelfCheck sc = hs::run_selfcheck(*e);  // builds the program
  for (auto _ : state) sc = hs::run_selfcheck(*e);
  state.counters["tets"] = double(sc.tets);
  state.counters["candidates"] = double(sc.candidates);
  state.counters["pairs"] = double(sc.pairs.size());
  state.counters["index_MB"] = double(sc.index_bytes) * 1e-6;
}

const int registered = [] {
  for (const auto& m : hs::bench::meshes(false))
    for (const auto& p : hs::bench::planes())
      for (auto [b, name] : {std::pair{hs::Backend::Serial, "serial"}, std::pair{hs::Backend::OpenCL, "opencl"}})
        benchmark::RegisterBenchmark(("BM_Slice/" + std::to_string(m.sites) + "/" + p.name + "/" + name).c_str(),
                                     [=](benchmark::State& st) { slice(st, m, p, b); })
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
  for (const auto& m : hs::bench::meshes(false)) {
    for (auto [b, name] : {std::pair{hs::Backend::Serial, "serial"}, std::pair{hs::Backend::OpenCL, "opencl"}})
      benchmark::RegisterBenchmark(("BM_CriticalPoints/" + std::to_string(m.sites) + "/" + name).c_str(),
                                   [=](benchmark::State& st) { critical_points(st, m, b); })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    benchmark::RegisterBenchmark(("BM_SectionShape/" + std::to_string(m.sites)).c_str(),
                                 [=](benchmark::State& st) { section_shape(st, m); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    for (auto [b, name] : {std::pair{hs::Backend::Serial, "serial"}, std::pair{hs::Backend::OpenCL, "opencl"}})
      benchmark::RegisterBenchmark(("BM_Timeline/" + std::to_string(m.sites) + "/" + name).c_str(),
                                   [=](benchmark::State& st) { timeline(st, m, b); })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    for (auto [b, name] : {std::pair{hs::Backend::Serial, "serial"}, std::pair{hs::Backend::OpenCL, "opencl"}})
      benchmark::RegisterBenchmark(("BM_SelfCheck/" + std::to_string(m.sites) + "/" + name).c_str(),
                                   [=](benchmark::State& st) { selfcheck(st, m, b); })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
  }
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
