// Gmsh's .msh, versions 2 and 4, ASCII and binary, read by Gmsh's SDK in hyperslice-gmsh
// (import/gmsh_helper.cpp: the process, its reasons and the layout of its answer).
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "complex/atomic_file.h"
#include "import/gmsh_process.h"
#include "import/tet_mesh.h"

namespace hs {

bool built_with_gmsh() {
#ifdef HS_WITH_GMSH
  return true;
#else
  return false;
#endif
}

namespace {

// Reads the helper's answer; every count is checked against the bytes left.
class Answer {
 public:
  explicit Answer(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    bytes_.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  }
  template <class T>
  T get() {
    T v{};
    take(&v, sizeof v);
    return v;
  }
  template <class T>
  void get(std::vector<T>& v, std::uint64_t n) {
    if (n > (bytes_.size() - at_) / sizeof(T)) throw std::runtime_error("Gmsh's answer is truncated");
    v.resize(n);
    take(v.data(), n * sizeof(T));
  }
  std::string get_string() {
    std::vector<char> s;
    get(s, get<std::uint32_t>());
    return {s.begin(), s.end()};
  }
  bool done() const { return at_ == bytes_.size(); }
  bool starts_with_magic() const { return bytes_.size() >= 8 && std::memcmp(bytes_.data(), "HSGMSH1", 8) == 0; }
  void skip(std::size_t n) { at_ += n; }

 private:
  void take(void* out, std::size_t n) {
    if (n > bytes_.size() - at_) throw std::runtime_error("Gmsh's answer is truncated");
    std::memcpy(out, bytes_.data() + at_, n);
    at_ += n;
  }
  std::vector<char> bytes_;
  std::size_t at_ = 0;
};

}  // namespace

std::string msh_header_problem(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return "cannot open for reading";
  char head[64] = {};
  f.read(head, sizeof head);
  const std::string text(head, static_cast<std::size_t>(f.gcount()));
  // Gmsh parses a .msh that is not MSH as a .geo script, whose SystemCall runs a shell
  // command: only a file that starts as MSH does (after blank space) reaches Gmsh.
  std::size_t at = 0;
  while (at < text.size() && (text[at] == ' ' || text[at] == '\t' || text[at] == '\r' || text[at] == '\n')) ++at;
  for (const std::string tag : {"$MeshFormat", "$NOD"}) {
    const std::size_t end = at + tag.size();
    if (text.compare(at, tag.size(), tag) == 0 && end < text.size() && (text[end] == '\n' || text[end] == '\r'))
      return "";
  }
  return "not an MSH file: it must begin with $MeshFormat (or the legacy $NOD); only MSH meshes are read, never Gmsh "
         "scripts (.geo)";
}

TetMesh read_gmsh_mesh(const std::string& path) {
  if (!built_with_gmsh())
    throw FileError(path, "this hyperslice was built without Gmsh: rebuild with -DHS_WITH_GMSH=ON (Debian libgmsh-dev) to read .msh");
  const std::string header = msh_header_problem(path);
  if (!header.empty()) throw FileError(path, header);
  TetMesh m;
  m.file = path;
  m.format = "Gmsh .msh";
  try {
    detail::ScratchFolder scratch;
    const std::string answer_path = scratch.file("mesh.bin");
    detail::run_gmsh_helper({"read", path, answer_path}, scratch);
    Answer a(answer_path);
    if (!a.starts_with_magic()) throw std::runtime_error("Gmsh's answer is not in the expected layout");
    a.skip(8);
    const std::uint64_t P = a.get<std::uint64_t>();
    std::vector<double> xyz;
    a.get(xyz, 3 * P);
    m.points.resize(P);
    for (std::uint64_t p = 0; p < P; ++p) m.points[p] = {xyz[3 * p], xyz[3 * p + 1], xyz[3 * p + 2]};
    const std::uint64_t T = a.get<std::uint64_t>();
    a.get(m.tets, 4 * T);
    a.get(m.cell_ids, T);
    for (std::uint64_t k = a.get<std::uint64_t>(); k > 0; --k) {
      const bool solid = a.get<std::uint8_t>() != 0;
      const std::string name = a.get_string();
      (solid ? m.skipped_solids : m.ignored_lower_dim)[name] += a.get<std::int64_t>();
    }
    for (std::uint64_t k = a.get<std::uint64_t>(); k > 0; --k) {
      PointArray arr;
      arr.name = a.get_string();
      arr.components = a.get<std::int32_t>();
      if (arr.components < 1 || arr.components > 64) throw std::runtime_error("Gmsh's answer is not in the expected layout");
      a.get(arr.values, P * static_cast<std::uint64_t>(arr.components));
      m.arrays.push_back(std::move(arr));
    }
    if (!a.done()) throw std::runtime_error("Gmsh's answer is not in the expected layout");
  } catch (const std::runtime_error& e) {
    throw FileError(path, e.what());
  }
  return m;
}

}  // namespace hs
