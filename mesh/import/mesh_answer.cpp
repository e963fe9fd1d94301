#include "import/mesh_answer.h"

#include <cstring>
#include <fstream>
#include <algorithm>
#include <stdexcept>
#include <vector>

namespace hs::detail {

namespace {

// Reads the helper's answer; every count is checked against the bytes left.
class Answer {
 public:
  explicit Answer(const std::string& path) {
    // One read of the whole answer (a byte-wise stream iterator is ten times slower here).
    std::ifstream f(path, std::ios::binary | std::ios::ate);
    const std::streamoff size = f ? static_cast<std::streamoff>(f.tellg()) : 0;
    bytes_.resize(static_cast<std::size_t>(std::max<std::streamoff>(size, 0)));
    f.seekg(0);
    f.read(bytes_.data(), static_cast<std::streamsize>(bytes_.size()));
    if (f.gcount() != static_cast<std::streamsize>(bytes_.size())) bytes_.clear();
  }
  template <class T>
  T get() {
    T v{};
    take(&v, sizeof v);
    return v;
  }
  template <class T>
  void get(std::vector<T>& v, std::uint64_t n) {
    if (n > (bytes_.size() - at_) / sizeof(T)) throw std::runtime_error("the answer is truncated");
    v.resize(n);
    take(v.data(), n * sizeof(T));
  }
  std::string get_string() {
    std::vector<char> s;
    get(s, get<std::uint32_t>());
    return {s.begin(), s.end()};
  }
  bool done() const { return at_ == bytes_.size(); }
  bool starts_with_magic() const { return bytes_.size() >= 8 && std::memcmp(bytes_.data(), kMeshAnswerMagic, 8) == 0; }
  void skip(std::size_t n) { at_ += n; }

 private:
  void take(void* out, std::size_t n) {
    if (n == 0) return;  // an empty array's data() may be null, which memcpy must not see
    if (n > bytes_.size() - at_) throw std::runtime_error("the answer is truncated");
    std::memcpy(out, bytes_.data() + at_, n);
    at_ += n;
  }
  std::vector<char> bytes_;
  std::size_t at_ = 0;
};

}  // namespace

TetMesh read_mesh_answer(const std::string& path, const std::string& file) {
  Answer a(path);
  if (!a.starts_with_magic()) throw std::runtime_error("the reader's answer is not in the expected layout");
  a.skip(8);
  TetMesh m;
  m.file = file;
  m.format = a.get_string();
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
    if (arr.components < 1 || arr.components > 64) throw std::runtime_error("the reader's answer is not in the expected layout");
    a.get(arr.values, P * static_cast<std::uint64_t>(arr.components));
    m.arrays.push_back(std::move(arr));
  }
  if (!a.done()) throw std::runtime_error("the reader's answer is not in the expected layout");
  return m;
}

}  // namespace hs::detail
