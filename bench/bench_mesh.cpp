// Meshing throughput: sites, relaxation, the seam triangulation (TetGen), sliver removal,
// gluing and validation at the paper's size and beyond, by method (the second argument):
// 0 the default (sized by the image, relaxed, Delaunay across the seams, slivers perturbed),
// 1 the method before the seams (the paper's density, faces constrained, TetGen's PLC stage),
// 2 the seams alone (the image's density, no relaxation, no sliver rounds).
//
//   build/bench/hs_bench_mesh                                  # all sizes (a few minutes)
//   build/bench/hs_bench_mesh --benchmark_filter='/6500/'      # paper size only
//
// Counters: tets, per-stage seconds of the last run, peak resident memory (MiB).
#include <benchmark/benchmark.h>

#include <map>
#include <vector>

#include "complex/complex_file.h"
#include "complex/device_form.h"
#include "complex/validate.h"
#include "meshing/mesher.h"
#include "meshing/sphere3.h"
#include "perf/memory.h"

namespace {

void BM_MeshTorus3(benchmark::State& state) {
  hs::SiteOptions o;
  o.sites = state.range(0);
  o.seed = 1;
  if (state.range(1) == 1) {
    o.density = hs::SiteDensity::Paper;
    o.seams = hs::Seams::Constrained;
  } else if (state.range(1) == 2) {
    o.relax = 0;
    o.sliver_rounds = 0;
  }
  hs::MeshReport report;
  std::int64_t tets = 0;
  for (auto _ : state) {
    report = hs::MeshReport();
    hs::TetComplex c = hs::mesh_model(hs::make_torus3(), o, &report);
    tets = c.num_tets();
    benchmark::DoNotOptimize(c.adj.data());
  }
  state.counters["tets"] = double(tets);
  for (const auto& s : report.stages) state.counters[s.name + "_s"] = s.seconds;
  state.counters["peak_MiB"] = hs::peak_rss_mib();
  state.counters["tets_per_s"] = benchmark::Counter(double(tets), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_MeshTorus3)->ArgsProduct({{6500}, {0, 1, 2}})->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_MeshTorus3)->ArgsProduct({{150000, 800000}, {0, 1, 2}})->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_MeshSphere3(benchmark::State& state) {
  std::int64_t tets = 0;
  for (auto _ : state) {
    hs::TetComplex c = hs::make_sphere3(static_cast<int>(state.range(0)));
    tets = c.num_tets();
  }
  state.counters["tets"] = double(tets);
}
BENCHMARK(BM_MeshSphere3)->Arg(3)->Arg(5)->Unit(benchmark::kMillisecond);

void BM_ValidateAndSave(benchmark::State& state) {
  hs::SiteOptions o;
  o.sites = state.range(0);
  const hs::TetComplex c = hs::mesh_model(hs::make_torus3(), o);
  const std::string path = "/tmp/hs_bench_validate.hsc";
  for (auto _ : state) {
    benchmark::DoNotOptimize(hs::validate(c).ok);
    hs::save_complex(c, path);
  }
  state.counters["tets"] = double(c.num_tets());
  std::remove(path.c_str());
}
BENCHMARK(BM_ValidateAndSave)->Arg(6500)->Arg(150000)->Unit(benchmark::kMillisecond);

// validate()'s linear passes (arg 1: threads, 0 every hardware thread) against the reference
// validator (arg 1: -1) on the same complex (docs/DESIGN.md, "Validation as linear passes").
void BM_Validate(benchmark::State& state) {
  hs::SiteOptions o;
  o.sites = state.range(0);
  static std::map<std::int64_t, hs::TetComplex> meshes;
  auto it = meshes.find(o.sites);
  if (it == meshes.end()) it = meshes.emplace(o.sites, hs::mesh_model(hs::make_torus3(), o)).first;
  const hs::TetComplex& c = it->second;
  const std::vector<std::uint32_t> glue = hs::pack_gluings(c);
  const hs::DeviceArrays d = hs::device_arrays(c, glue);
  const std::int64_t threads = state.range(1);
  for (auto _ : state) {
    const hs::Validation v = threads < 0 ? hs::validate_reference(c) : hs::validate(d, static_cast<unsigned>(threads));
    if (!v.ok) state.SkipWithError(v.error.c_str());
  }
  state.counters["tets"] = double(c.num_tets());
  state.counters["ns_per_tet"] =
      benchmark::Counter(double(c.num_tets()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Validate)->ArgsProduct({{6500, 150000}, {-1, 1, 0}})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
