#include "cluster/mpi_run.h"

#include <mpi.h>

#include <cassert>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <string>
#include <vector>

#include "cluster/deal.h"
#include "cluster/file_rows.h"
#include "cluster/share.h"
#include "complex/trusted_file.h"
#include "files/error.h"
#include "files/messages.h"

namespace hs {

namespace {

bool launched_by_mpirun() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}

int world_rank = 0, world_size = 1;
bool started = false;

// The error a step of the run met on some rank, the same on every rank: each rank runs `step`,
// then all learn whether one failed and the lowest such rank's message, which every rank throws,
// naming that rank ("rank 1 of 4: ...").
template <class Step>
void together(Step&& step) {
  std::string what;
  try {
    step();
  } catch (const std::exception& e) {
    what = e.what();
    if (what.empty()) what = "error";
  }
  int failed = what.empty() ? world_size : world_rank, first = world_size;
  MPI_Allreduce(&failed, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (first == world_size) return;
  int length = first == world_rank ? static_cast<int>(what.size()) : 0;
  MPI_Bcast(&length, 1, MPI_INT, first, MPI_COMM_WORLD);
  std::string message(static_cast<std::size_t>(length), '\0');
  if (first == world_rank) message = what;
  MPI_Bcast(message.data(), length, MPI_CHAR, first, MPI_COMM_WORLD);
  throw Error("rank " + std::to_string(first) + " of " + std::to_string(world_size) + ": " + message);
}

// The bytes pack() makes of a piece: the figures, four counts, then per vertex a key, a position,
// a normal and a colour, the triangles' ids, their tetrahedra and the cut tetrahedra.
std::size_t packed_bytes(const SectionPiece& p) {
  return sizeof(RankFigures) + 4 * 8 + (8 + 16 + 16 + 4) * p.key.size() + 4 * p.triangles.size() +
         8 * p.triangle_tet.size() + 8 * p.active_tets.size();
}

// A piece as bytes: the rank's figures, counts, then each array.
std::vector<char> pack(const SectionPiece& p, const RankFigures& f) {
  const std::uint64_t counts[4] = {p.key.size(), p.triangles.size(), p.triangle_tet.size(), p.active_tets.size()};
  std::vector<char> out;
  out.reserve(packed_bytes(p));
  auto put = [&](const void* data, std::size_t n) {
    const char* c = static_cast<const char*>(data);
    out.insert(out.end(), c, c + n);
  };
  static_assert(std::is_trivially_copyable_v<RankFigures>, "figures travel as bytes");
  put(&f, sizeof f);
  put(counts, sizeof counts);
  put(p.key.data(), 8 * p.key.size());
  put(p.position.data(), 16 * p.position.size());
  put(p.normal.data(), 16 * p.normal.size());
  put(p.rgba.data(), 4 * p.rgba.size());
  put(p.triangles.data(), 4 * p.triangles.size());
  put(p.triangle_tet.data(), 8 * p.triangle_tet.size());
  put(p.active_tets.data(), 8 * p.active_tets.size());
  return out;
}

SectionPiece unpack(const char* at, RankFigures& f) {
  std::memcpy(&f, at, sizeof f);
  at += sizeof f;
  std::uint64_t counts[4];
  std::memcpy(counts, at, sizeof counts);
  at += sizeof counts;
  SectionPiece p;
  auto get = [&](auto& v, std::size_t n) {
    v.resize(n);
    std::memcpy(v.data(), at, n * sizeof(v[0]));
    at += n * sizeof(v[0]);
  };
  get(p.key, counts[0]);
  get(p.position, counts[0]);
  get(p.normal, counts[0]);
  get(p.rgba, counts[0]);
  get(p.triangles, counts[1]);
  get(p.triangle_tet, counts[2]);
  get(p.active_tets, counts[3]);
  return p;
}

// A rank's piece as a surface of its own (its file of a parallel .pvtp): the piece's vertices in
// key order, its triangles over them, the whole complex's tetrahedron ids.
Surface piece_surface(const SectionPiece& p) {
  Surface s;
  s.position = p.position;
  s.normal = p.normal;
  s.rgba = p.rgba;
  s.triangles = p.triangles;
  s.triangle_tet.assign(p.triangle_tet.begin(), p.triangle_tet.end());
  s.active_tets.assign(p.active_tets.begin(), p.active_tets.end());
  return s;
}

// Every rank's share sliced by h, merged on rank 0 (others get an empty section).
class DistributedSource final : public SectionSource {
 public:
  DistributedSource(RankShare share, const EngineOptions& options, double read_s) : share_(std::move(share)) {
    if (share_.own > 0) engine_ = make_share_engine(share_, options);
    mine_.rank = world_rank;
    mine_.own_tets = share_.own;
    mine_.ghost_tets = share_.num_tets() - share_.own;
    mine_.read_s = read_s;
  }
  void slice(const Hyperplane& h, Surface& out) override {
    using Clock = std::chrono::steady_clock;
    auto ms = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    SectionPiece mine;
    const auto t0 = Clock::now();
    if (engine_) engine_->slice(h, local_);
    const auto t1 = Clock::now();
    if (engine_) mine = own_piece(share_, local_);
    mine_.cut_tets = static_cast<std::int64_t>(mine.active_tets.size());
    mine_.slice_ms = ms(t0, t1);
    mine_.piece_ms = ms(t1, Clock::now());
    mine_.bytes = static_cast<std::int64_t>(packed_bytes(mine));
    mine_.exchange_ms = last_exchange_ms_;  // a slice's own exchange is timed after it is sent
    const auto t2 = Clock::now();
    const std::vector<char> bytes = pack(mine, mine_);
    assert(bytes.size() == packed_bytes(mine));
    long long n = static_cast<long long>(bytes.size());
    std::vector<long long> sizes(world_rank == 0 ? world_size : 0);
    MPI_Gather(&n, 1, MPI_LONG_LONG, sizes.data(), 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    std::vector<int> counts, displs;
    std::vector<char> all;
    if (world_rank == 0) {
      long long total = 0;
      for (const long long s : sizes) {
        if (total + s > (1ll << 31) - 1) throw std::length_error("a section of more than 2 GiB gathered to rank 0");
        displs.push_back(static_cast<int>(total));
        counts.push_back(static_cast<int>(s));
        total += s;
      }
      all.resize(static_cast<std::size_t>(total));
    }
    MPI_Gatherv(bytes.data(), static_cast<int>(n), MPI_CHAR, all.data(), counts.data(), displs.data(), MPI_CHAR, 0,
                MPI_COMM_WORLD);
    last_exchange_ms_ = ms(t2, Clock::now());
    out = Surface{};
    piece_made_ = false;
    mine_piece_ = std::move(mine);
    if (world_rank != 0) return;
    std::vector<SectionPiece> pieces;
    figures_.assign(static_cast<std::size_t>(world_size), RankFigures{});
    for (int r = 0; r < world_size; ++r) pieces.push_back(unpack(all.data() + displs[r], figures_[r]));
    figures_[0].exchange_ms = last_exchange_ms_;
    const auto t3 = Clock::now();
    out = merge_pieces(pieces);
    figures_[0].merge_ms = ms(t3, Clock::now());
  }
  // The lower-link code and height of every vertex of the whole complex, on every rank
  // (a VertexStars share): each rank's engine finds those of the vertices it reports
  // (reported_vertices), and all ranks gather them. Collective.
  void vertex_links(const Hyperplane& h, std::vector<std::uint32_t>& code, std::vector<float>& height) {
    struct Link {
      std::int64_t vertex;
      std::uint32_t code;
      float height;
    };
    static_assert(sizeof(Link) == 16 && std::is_trivially_copyable_v<Link>, "links travel as bytes");
    std::vector<Link> mine;
    if (engine_) {
      std::vector<std::uint32_t> local_code;
      std::vector<float> local_height;
      engine_->vertex_links(h, local_code, local_height);
      for (const std::int32_t v : reported_vertices(share_))
        mine.push_back({share_.global_vertex[static_cast<std::size_t>(v)], local_code[static_cast<std::size_t>(v)],
                        local_height[static_cast<std::size_t>(v)]});
    }
    int n = static_cast<int>(16 * mine.size());
    std::vector<int> counts(static_cast<std::size_t>(world_size)), displs(static_cast<std::size_t>(world_size));
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    long long total = 0;
    for (int r = 0; r < world_size; ++r) {
      displs[static_cast<std::size_t>(r)] = static_cast<int>(total);
      total += counts[static_cast<std::size_t>(r)];
    }
    if (total > (1ll << 31) - 1) throw std::length_error("more than 2 GiB of vertex links gathered");
    std::vector<Link> all(static_cast<std::size_t>(total / 16));
    MPI_Allgatherv(mine.data(), n, MPI_BYTE, all.data(), counts.data(), displs.data(), MPI_BYTE, MPI_COMM_WORLD);
    const std::size_t V = static_cast<std::size_t>(vertices_);
    code.assign(V, 0);
    height.assign(V, 0.0f);
    std::vector<std::uint8_t> seen(V, 0);
    for (const Link& l : all) {
      if (l.vertex < 0 || static_cast<std::size_t>(l.vertex) >= V || seen[static_cast<std::size_t>(l.vertex)])
        throw std::logic_error("the ranks' vertex links overlap or fall outside the complex");
      seen[static_cast<std::size_t>(l.vertex)] = 1;
      code[static_cast<std::size_t>(l.vertex)] = l.code;
      height[static_cast<std::size_t>(l.vertex)] = l.height;
    }
    if (all.size() != V) throw std::logic_error("the ranks' vertex links miss a vertex of the complex");
  }
  void set_vertices(std::int64_t v) { vertices_ = v; }
  std::string engine_backend() const { return engine_ ? engine_->backend() : "serial"; }
  std::vector<RankFigures> rank_figures() const override { return figures_; }
  int pieces() const override { return world_size; }
  int piece_index() const override { return world_rank; }
  // Made when a writer asks (a parallel file), not for every slice.
  const Surface& piece(const Surface&) const override {
    if (!piece_made_) piece_ = piece_surface(mine_piece_), piece_made_ = true;
    return piece_;
  }
  void before_commit() override { MPI_Barrier(MPI_COMM_WORLD); }
  std::string backend() const override { return engine_ ? engine_->backend() : "serial"; }
  std::string device() const override {
    return (engine_ ? engine_->device() : std::string("none")) + ", " + std::to_string(world_size) + " MPI ranks";
  }

 private:
  RankShare share_;
  std::unique_ptr<Engine> engine_;
  Surface local_;
  SectionPiece mine_piece_;  // of the last slice
  mutable Surface piece_;
  mutable bool piece_made_ = false;
  RankFigures mine_;
  std::int64_t vertices_ = 0;         // of the whole complex
  double last_exchange_ms_ = 0.0;     // this rank's gather of the slice before
  std::vector<RankFigures> figures_;  // on rank 0: every rank's, for the last slice
};

// The whole complex as one engine to the timeline (topology/timeline.h), on every rank at once:
// its slices are the distributed source's (rank 0 gets the section, the others empty ones),
// its vertex links gathered from the ranks. Every rank calls the same queries in the same order
// (the timeline chooses its slices from the critical points, which all ranks share).
class DistributedEngine final : public Engine {
 public:
  explicit DistributedEngine(DistributedSource& source) : source_(source) {}
  void slice(const Hyperplane& h, Surface& out) override { source_.slice(h, out); }
  std::string backend() const override { return source_.engine_backend(); }
  void vertex_links(const Hyperplane& h, std::vector<std::uint32_t>& code, std::vector<float>& height) override {
    source_.vertex_links(h, code, height);
  }
  void double_pairs(DoublePairs&) override {
    throw ArgumentError("the self-check needs the whole complex; not under mpirun");
  }
  std::string device() const override { return source_.device(); }
  unsigned parallelism() const override { return static_cast<unsigned>(world_size); }

 private:
  DistributedSource& source_;
};

}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
  if (!launched_by_mpirun()) return;
  MPI_Init(&argc, &argv);
  started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &world_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world_size);
}

MpiSession::~MpiSession() {
  if (started) MPI_Finalize();
}

int mpi_rank() { return world_rank; }
int mpi_size() { return world_size; }

namespace {

// What every distributed command starts with: the file's layout and remembered validation
// (rank 0's cache), its digest checked over the blocks a share per rank, and this rank's share.
struct OpenedShare {
  ComplexFile::Layout layout;
  std::unique_ptr<DistributedSource> source;
};

OpenedShare open_distributed(const std::string& file, const EngineOptions& engine, ShareHalo halo) {
  OpenedShare o;
  // The file's validation, remembered by rank 0 (the cache is the user's, perhaps on its node
  // only), and its orientation, which every rank's hue needs.
  int non_orientable = 0;
  together([&] {
    o.layout = ComplexFile::read_layout(file);
    if (world_rank == 0) {
      const auto v = remembered_validation(o.layout.key, o.layout.vertices, o.layout.tets);
      if (!v)
        throw FileError(file, "not validated on this machine: run 'hyperslice validate " + file +
                                  "' once in one process (a full validation needs the whole complex)");
      non_orientable = v->topology.oriented ? 0 : 1;
    }
  });
  MPI_Bcast(&non_orientable, 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::unique_ptr<FileRows> rows;
  together([&] { rows = std::make_unique<FileRows>(file, non_orientable != 0); });
  // The digest: each rank hashes blocks rank, rank + N, ...; all learn every block's digest.
  const std::size_t blocks = rows->blocks();
  std::vector<unsigned char> digests(32 * blocks, 0), mine(32 * blocks, 0);
  together([&] {
    for (const auto& [b, d] : rows->block_digests(static_cast<std::size_t>(world_rank), static_cast<std::size_t>(world_size)))
      std::memcpy(mine.data() + 32 * b, d.data(), 32);
  });
  MPI_Allreduce(mine.data(), digests.data(), static_cast<int>(digests.size()), MPI_UNSIGNED_CHAR, MPI_BOR, MPI_COMM_WORLD);
  together([&] {
    if (sha256(digests.data(), digests.size()) != o.layout.digest)
      throw FileError(file, "digest: the data does not match its digest (the file is damaged)");
  });
  const Deal deal = deal_round_robin(o.layout.tets, world_size);
  together([&] {
    const auto start = std::chrono::steady_clock::now();
    RankShare share = make_share(*rows, deal, world_rank, halo);
    const double read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    o.source = std::make_unique<DistributedSource>(std::move(share), engine, read_s);
  });
  return o;  // the share holds its own copy of what it read
}

}  // namespace

void run_distributed_slice(const SliceJob& job, const std::function<void(const SectionReport&)>& on_section) {
  together([&] {
    if (job.crossings) throw ArgumentError("--crossings: the self-check needs the whole complex; not under mpirun");
    if (world_rank == 0) check_slice_job(job);
  });
  OpenedShare opened = open_distributed(job.file, job.engine, ShareHalo::Edges);
  const ComplexFile::Layout& layout = opened.layout;
  DistributedSource* source = opened.source.get();
  const SliceSubject subject{layout.provenance, layout.field_name, layout.field_scale, layout.tets};
  try {
    run_slice_job_on(job, subject, *source, world_rank == 0, on_section);
  } catch (const std::exception& e) {
    // A failure among the collective slices (an output that cannot be written after all): the
    // other ranks wait in a gather this rank will not join, so the run ends here, the outputs
    // staged so far removed as the error unwound.
    std::cerr << "hyperslice: error: rank " << world_rank << " of " << world_size << ": " << one_line(e.what()) << "\n";
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
}

TimelineReport run_distributed_timeline(const TimelineJob& job) {
  if (!(job.options.min_persistence >= 0.0 && job.options.min_persistence < 1.0))
    throw ArgumentError("--min-persistence must be in [0, 1)");
  const Hyperplane h = Hyperplane::make(job.normal, 0.0);
  OpenedShare opened = open_distributed(job.file, job.engine, ShareHalo::VertexStars);
  opened.source->set_vertices(opened.layout.vertices);
  DistributedEngine engine(*opened.source);
  TimelineOptions options = job.options;
  if (world_rank != 0) options.progress = nullptr;
  Timeline timeline;
  try {
    timeline = compute_timeline(engine, h, options);
  } catch (const std::exception& e) {
    // As a slice's: the other ranks wait in a collective this rank will not join.
    std::cerr << "hyperslice: error: rank " << world_rank << " of " << world_size << ": " << one_line(e.what()) << "\n";
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  const TimelineReport r = timeline_report(job, std::move(timeline), opened.layout.field_name, opened.layout.field_scale);
  return r;
}

}  // namespace hs
