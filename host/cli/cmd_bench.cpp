// hyperslice bench: slicing throughput, stage by stage, against the sequential path and the
// machine's memory bandwidth, on the benchmark spec's meshes and hyperplanes.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>
#include <vector>

#include "arguments.h"
#include "commands.h"
#include "complex_io.h"
#include "engine/engine.h"
#include "json_writer.h"
#include "mesher.h"
#include "spec.h"

namespace hs::cli {

namespace {

namespace fs = std::filesystem;

struct BenchArgs {
  bool quick = false, json = false;
  std::string cache;
  int repeat = 0;
  int child_threads = 0;  // internal: run only the OpenCL records in a child with this many threads
};

std::string default_cache() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "bench-cache";
  buf[n] = 0;
  return (fs::path(buf).parent_path().parent_path() / "bench-cache").string();
}

// The paper's 3-torus at this size, meshed once and cached.
TetComplex cached_mesh(const std::string& dir, const bench::MeshSpec& m, bool quiet) {
  const std::string path = dir + "/torus3_" + std::to_string(m.sites) + "_seed" + std::to_string(m.seed) + ".hsc";
  if (fs::exists(path)) {
    try {
      return load_complex(path);
    } catch (const FileError&) {
      // a stale or damaged cache entry: mesh again
    }
  }
  if (!quiet) std::cerr << "[bench] meshing torus3 with " << m.sites << " sites (cached in " << path << ")" << std::endl;
  SiteOptions o;
  o.sites = m.sites;
  o.seed = m.seed;
  TetComplex c = mesh_model(make_torus3(), o);
  fs::create_directories(dir);
  save_complex(c, path);
  return c;
}

// Read bandwidth of this machine: two threads summing a 256 MiB buffer (64 MiB quick), best
// of three passes, in bytes per second.
double read_bandwidth(bool quick) {
  const std::size_t n = (quick ? 64u : 256u) << 17;  // doubles
  std::vector<double> a(n, 1.0);
  double best = 0.0;
  for (int pass = 0; pass < 3; ++pass) {
    std::atomic<double> total{0.0};
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::thread> threads;
    const unsigned k = std::max(1u, std::thread::hardware_concurrency());
    for (unsigned i = 0; i < k; ++i)
      threads.emplace_back([&, i] {
        double s = 0.0;
        for (std::size_t j = i * n / k; j < (i + 1) * n / k; ++j) s += a[j];
        double cur = total.load();
        while (!total.compare_exchange_weak(cur, cur + s)) {}
      });
    for (auto& t : threads) t.join();
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (total.load() != double(n)) throw std::logic_error("bandwidth probe miscounted");
    best = std::max(best, double(n * sizeof(double)) / sec);
  }
  return best;
}

double peak_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

struct Record {
  std::int64_t sites = 0, tets = 0, vertices = 0, active = 0, triangles = 0;
  std::string plane, backend, device;
  int threads = 0;
  double median_ms = 0, min_ms = 0, max_ms = 0, bytes_per_tet = 0, floor_ms = 0, peak_mib = 0;
  double ratio_to_serial = 0;  // serial ms / this ms (same process)
  std::vector<StageTime> stages;
};

Record measure(Engine& e, const TetComplex& c, const bench::MeshSpec& m, const bench::PlaneSpec& p, int repeat,
               double bandwidth, int threads) {
  const Hyperplane h = Hyperplane::make(p.normal, p.offset);
  Surface s;
  e.slice(h, s);  // warm-up
  std::vector<double> ms;
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    e.slice(h, s);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  Record r;
  r.sites = m.sites;
  r.tets = c.num_tets();
  r.vertices = c.num_vertices();
  r.active = static_cast<std::int64_t>(s.active_tets.size());
  r.triangles = static_cast<std::int64_t>(s.num_triangles());
  r.plane = p.name;
  r.backend = e.backend();
  r.device = e.device();
  r.threads = threads;
  r.median_ms = ms[ms.size() / 2];
  r.min_ms = ms.front();
  r.max_ms = ms.back();
  r.bytes_per_tet = device_bytes_per_tet(c);
  r.floor_ms = 1e3 * r.bytes_per_tet * double(r.tets) / bandwidth;
  r.peak_mib = peak_mib();
  return r;
}

void print_json(const Record& r, double bandwidth) {
  JsonWriter j;
  j.begin().field("sites", r.sites).field("tets", r.tets).field("vertices", r.vertices).field("plane", r.plane)
      .field("active_tets", r.active).field("triangles", r.triangles).field("backend", r.backend)
      .field("device", r.device).field("threads", r.threads).field("ms", r.median_ms).field("ms_min", r.min_ms)
      .field("ms_max", r.max_ms).field("mtets_per_s", double(r.tets) / (r.median_ms * 1e3))
      .field("triangles_per_s", double(r.triangles) / (r.median_ms * 1e-3)).field("bytes_per_tet", r.bytes_per_tet)
      .field("bandwidth_gb_s", bandwidth * 1e-9).field("floor_ms", r.floor_ms)
      .field("ratio_to_floor", r.median_ms / r.floor_ms).field("peak_mib", r.peak_mib);
  if (r.ratio_to_serial > 0) j.field("speedup_vs_serial", r.ratio_to_serial);
  j.key("stages_ms").begin();
  for (const auto& s : r.stages) j.field(s.name, s.ms);
  j.end().end();
  std::cout << j.str() << std::endl;
}

std::vector<StageTime> stages_of(const TetComplex& c, Backend b, const bench::PlaneSpec& p) {
  EngineOptions o;
  o.backend = b;
  o.profile = true;
  auto e = make_engine(c, o);
  Surface s;
  const Hyperplane h = Hyperplane::make(p.normal, p.offset);
  e->slice(h, s);
  std::vector<StageTime> best;
  for (int r = 0; r < 5; ++r) {
    e->slice(h, s);
    const std::vector<StageTime> merged = merge_stages(e->last_stages());
    if (best.empty()) best = merged;
    else
      for (std::size_t k = 0; k < best.size() && k < merged.size(); ++k) best[k].ms = std::min(best[k].ms, merged[k].ms);
  }
  return best;
}

void run_bench(const BenchArgs& a) {
  const std::string cache = a.cache.empty() ? default_cache() : a.cache;
  const int repeat = a.repeat > 0 ? a.repeat : (a.quick ? 5 : 21);
  const bool quiet = a.json || a.child_threads > 0;
  const double bandwidth = read_bandwidth(a.quick);
  const char* env_threads = std::getenv("POCL_MAX_PTHREAD_COUNT");
  const int threads = env_threads ? std::atoi(env_threads) : static_cast<int>(std::thread::hardware_concurrency());
  std::vector<Record> records;
  for (const auto& m : bench::meshes(a.quick)) {
    const TetComplex c = cached_mesh(cache, m, quiet);
    std::unique_ptr<Engine> serial = a.child_threads > 0 ? nullptr : make_engine(c, {Backend::Serial});
    auto opencl = make_engine(c, {Backend::OpenCL});
    for (const auto& p : bench::planes()) {
      if (!quiet) std::cerr << "[bench] " << m.sites << " sites, " << p.name << std::endl;
      Record ro = measure(*opencl, c, m, p, repeat, bandwidth, threads);
      ro.stages = stages_of(c, Backend::OpenCL, p);
      if (serial) {
        Record rs = measure(*serial, c, m, p, repeat, bandwidth, 1);
        rs.stages = stages_of(c, Backend::Serial, p);
        ro.ratio_to_serial = rs.median_ms / ro.median_ms;
        records.push_back(rs);
      }
      records.push_back(ro);
    }
  }
  // Thread scaling: the OpenCL path again in children with 1 and 2 PoCL threads (PoCL reads
  // POCL_MAX_PTHREAD_COUNT once, at start-up).
  std::vector<std::string> scaling;
  if (a.child_threads == 0) {
    char exe[4096];
    const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n > 0) {
      exe[n] = 0;
      for (int t : {1, 2}) {
        const std::string cmd = "POCL_MAX_PTHREAD_COUNT=" + std::to_string(t) + " '" + exe + "' bench --child-threads " +
                                std::to_string(t) + " --cache '" + cache + "' --repeat " + std::to_string(repeat) +
                                (a.quick ? " --quick" : "");
        if (!quiet) std::cerr << "[bench] OpenCL path with " << t << " PoCL thread(s)" << std::endl;
        std::FILE* pipe = ::popen(cmd.c_str(), "r");
        if (!pipe) continue;
        char line[8192];
        while (std::fgets(line, sizeof line, pipe)) {
          if (a.json) {
            scaling.push_back(line);
            continue;
          }
          std::string l(line);
          auto grab = [&](const std::string& key) {
            const auto k = l.find("\"" + key + "\":");
            if (k == std::string::npos) return std::string("?");
            const auto from = k + key.size() + 3;
            return l.substr(from, l.find_first_of(",}", from) - from);
          };
          scaling.push_back("  " + grab("sites") + " sites, " + grab("plane") + ", " + std::to_string(t) +
                            " thread(s): " + grab("ms") + " ms\n");
        }
        ::pclose(pipe);
      }
    }
  }
  if (a.json || a.child_threads > 0) {
    for (const auto& r : records) print_json(r, bandwidth);
    for (const auto& l : scaling) std::cout << l;
    return;
  }
  std::cout << "read bandwidth " << std::fixed << std::setprecision(1) << bandwidth * 1e-9 << " GB/s ("
            << std::thread::hardware_concurrency() << " threads)\n"
            << "sites    tets      plane    backend  cut     triangles  ms (min..max)         Mtets/s  floor ms  x floor  vs serial\n";
  for (const auto& r : records) {
    std::cout << std::left << std::setw(9) << r.sites << std::setw(10) << r.tets << std::setw(9) << r.plane << std::setw(9)
              << r.backend << std::setw(8) << r.active << std::setw(11) << r.triangles << std::right << std::setprecision(2)
              << std::setw(7) << r.median_ms << " (" << r.min_ms << ".." << r.max_ms << ")  " << std::setw(7)
              << double(r.tets) / (r.median_ms * 1e3) << "  " << std::setw(8) << r.floor_ms << "  " << std::setw(7)
              << r.median_ms / r.floor_ms << "  ";
    if (r.ratio_to_serial > 0) std::cout << std::setprecision(2) << r.ratio_to_serial << "x";
    std::cout << "\n";
  }
  std::cout << "OpenCL path by PoCL threads (POCL_MAX_PTHREAD_COUNT):\n";
  for (const auto& l : scaling) std::cout << l;
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Slicing throughput: the OpenCL path against the sequential path and the machine's bandwidth");
  cmd->add_flag("--quick", a->quick, "the paper-size mesh only, few repetitions");
  cmd->add_flag("--json", a->json, "one JSON record per line");
  cmd->add_option("--cache", a->cache, "folder for the meshes (default: build/bench-cache)");
  cmd->add_option("--repeat", a->repeat, "timed slices per record (default 21, quick 5)");
  cmd->add_option("--child-threads", a->child_threads, "internal: thread-scaling child")->group("");
  cmd->callback([a] { run_bench(*a); });
}

}  // namespace hs::cli
