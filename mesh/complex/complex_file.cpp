#include "complex/complex_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "files/atomic_file.h"
#include "files/checksum.h"

namespace hs {

namespace {

constexpr char kMagic[8] = {'H', 'S', 'L', 'C', 'P', 'L', 'X', '\0'};
constexpr std::size_t kHeaderBytes = 48;
constexpr std::uint32_t kFlagParam = 1, kFlagNormal4 = 2, kFlagExactNormals = 4, kFlagField = 8;
constexpr std::uint32_t kKnownFlags = kFlagParam | kFlagNormal4 | kFlagExactNormals | kFlagField;

struct Header {
  char magic[8];
  std::uint32_t version, flags;
  std::uint64_t vertices, tets;
  std::uint32_t provenance_bytes, field_name_bytes;
  std::uint64_t checksum;
};
static_assert(sizeof(Header) == kHeaderBytes, "header layout");

template <class T>
void append(std::vector<char>& out, const std::vector<T>& v) {
  const char* p = reinterpret_cast<const char*>(v.data());
  out.insert(out.end(), p, p + v.size() * sizeof(T));
}

const char* file_kind(mode_t m) {
  if (S_ISDIR(m)) return "a directory";
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

}  // namespace

std::string sanitized_utf8(const std::string& in) {
  static const char kReplacement[] = "\xEF\xBF\xBD";  // U+FFFD
  std::string out;
  const auto* p = reinterpret_cast<const unsigned char*>(in.data());
  const std::size_t n = in.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char b = p[i];
    std::size_t len = b < 0x80 ? 1 : (b >> 5) == 6 ? 2 : (b >> 4) == 14 ? 3 : (b >> 3) == 30 ? 4 : 0;
    bool ok = len > 0 && i + len <= n;
    for (std::size_t k = 1; ok && k < len; ++k) ok = (p[i + k] >> 6) == 2;
    if (ok && len > 1) {
      // Shortest form only, no surrogates, nothing beyond U+10FFFF.
      std::uint32_t cp = b & (0x7F >> len);
      for (std::size_t k = 1; k < len; ++k) cp = (cp << 6) | (p[i + k] & 0x3F);
      const std::uint32_t min[5] = {0, 0, 0x80, 0x800, 0x10000};
      ok = cp >= min[len] && cp <= 0x10FFFF && !(cp >= 0xD800 && cp <= 0xDFFF);
    }
    if (ok && len == 1 && (b < 0x20 || b == 0x7F)) ok = false;  // control characters
    if (ok) out.append(in, i, len), i += len;
    else out += kReplacement, i += 1;
  }
  return out;
}

TetComplex load_valid_complex(const std::string& path, Validation* validation) {
  TetComplex c = load_complex(path);
  const Validation v = validate(c);
  if (validation) *validation = v;
  if (!v.ok) throw FileError(path, "not a valid complex: " + v.error);
  return c;
}

void save_complex(const TetComplex& c, const std::string& path, OutputSet* set) {
  std::vector<char> body;
  body.insert(body.end(), c.provenance.begin(), c.provenance.end());
  if (c.is_graph()) {
    body.insert(body.end(), c.field_name.begin(), c.field_name.end());
    append(body, std::vector<double>{c.field_scale});
  }
  append(body, c.position);
  if (c.has_param()) append(body, c.param);
  if (!c.normal4.empty()) append(body, c.normal4);
  append(body, c.tet_vertices);
  append(body, c.adj);
  append(body, c.pmt);
  Header h{};
  std::memcpy(h.magic, kMagic, 8);
  h.version = kComplexFileVersion;
  h.flags = (c.has_param() ? kFlagParam : 0) | (c.normal4.empty() ? 0 : kFlagNormal4) |
            (c.exact_normals && !c.normal4.empty() ? kFlagExactNormals : 0) | (c.is_graph() ? kFlagField : 0);
  h.vertices = static_cast<std::uint64_t>(c.num_vertices());
  h.tets = static_cast<std::uint64_t>(c.num_tets());
  h.provenance_bytes = static_cast<std::uint32_t>(c.provenance.size());
  h.field_name_bytes = static_cast<std::uint32_t>(c.field_name.size());
  h.checksum = checksum64(body.data(), body.size());
  write_output(path, [&](std::ostream& f) {
    f.write(reinterpret_cast<const char*>(&h), sizeof h);
    f.write(body.data(), static_cast<std::streamsize>(body.size()));
  }, set);
}

TetComplex load_complex(const std::string& path) {
  // A FIFO or a device would block or never end: only a regular file is read.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw FileError(path, std::string("cannot open: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw FileError(path, std::string("not a regular file (") + file_kind(st.st_mode) + ")");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw FileError(path, std::string("cannot open: ") + std::strerror(errno));
  std::vector<char> bytes(static_cast<std::size_t>(st.st_size));
  f.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (static_cast<std::size_t>(f.gcount()) != bytes.size() || f.peek() != std::char_traits<char>::eof())
    throw FileError(path, "read failed (the file changed while it was read)");
  return parse_complex(path, bytes.data(), bytes.size());
}

TetComplex parse_complex(const std::string& path, const char* data, std::size_t bytes) {
  const std::uint64_t size = bytes;
  Header h{};
  if (size < kHeaderBytes) throw FileError(path, "truncated: " + std::to_string(size) + " bytes, shorter than the header");
  std::memcpy(&h, data, sizeof h);
  if (std::memcmp(h.magic, kMagic, 8) != 0) throw FileError(path, "magic: not a hyperslice complex file");
  if (h.version != kComplexFileVersion)
    throw FileError(path, "version: " + std::to_string(h.version) + ", this build reads version " +
                              std::to_string(kComplexFileVersion));
  if (h.flags & ~kKnownFlags) throw FileError(path, "flags: unknown bits set");
  if ((h.flags & kFlagExactNormals) && !(h.flags & kFlagNormal4))
    throw FileError(path, "flags: exact normals without normals");
  if (!(h.flags & kFlagField) && h.field_name_bytes != 0)
    throw FileError(path, "reserved: " + std::to_string(h.field_name_bytes) + ", must be 0 without a field (flag 8)");
  if ((h.flags & kFlagField) && (h.field_name_bytes == 0 || h.field_name_bytes > 4096))
    throw FileError(path, "field name: " + std::to_string(h.field_name_bytes) + " bytes, must be 1..4096");
  if (h.vertices > (1ull << 31) || h.tets > (1ull << 29))
    throw FileError(path, "counts: " + std::to_string(h.vertices) + " vertices, " + std::to_string(h.tets) +
                              " tetrahedra, beyond what this format holds");
  const std::uint64_t V = h.vertices, T = h.tets;
  const std::uint64_t field_bytes = (h.flags & kFlagField) ? h.field_name_bytes + 8ull : 0;
  const std::uint64_t expected = kHeaderBytes + h.provenance_bytes + field_bytes + 16 * V +
                                 ((h.flags & kFlagParam) ? 12 * V : 0) +
                                 ((h.flags & kFlagNormal4) ? 16 * V : 0) + 16 * T + 16 * T + 4 * T;
  if (size < expected)
    throw FileError(path, "truncated: " + std::to_string(size) + " bytes, the header promises " + std::to_string(expected));
  if (size > expected)
    throw FileError(path, "size: " + std::to_string(size - expected) + " unexpected bytes after the data");
  const char* body = data + kHeaderBytes;
  if (checksum64(body, size - kHeaderBytes) != h.checksum)
    throw FileError(path, "checksum: the data does not match its checksum (the file is damaged)");
  TetComplex c;
  std::size_t at = 0;
  auto take = [&](auto& v, std::uint64_t n) {
    v.resize(n);
    if (n > 0) std::memcpy(static_cast<void*>(v.data()), body + at, n * sizeof(v[0]));
    at += n * sizeof(v[0]);
  };
  c.provenance = sanitized_utf8(std::string(body, h.provenance_bytes));
  at = h.provenance_bytes;
  if (h.flags & kFlagField) {
    c.field_name = sanitized_utf8(std::string(body + at, h.field_name_bytes));
    at += h.field_name_bytes;
    std::memcpy(&c.field_scale, body + at, 8);
    at += 8;
    // A normal number whose inverse is finite (T = w / K): a subnormal K such as 5e-324
    // would make every isovalue infinite.
    if (!std::isnormal(c.field_scale) || !std::isfinite(1.0 / c.field_scale) || std::fabs(c.field_scale) > 1e30) {
      std::ostringstream k;
      k << c.field_scale;
      throw FileError(path, "field scale: " + k.str() + ", must be a normal number of magnitude at most 1e30");
    }
  }
  take(c.position, V);
  if (h.flags & kFlagParam) take(c.param, V);
  if (h.flags & kFlagNormal4) take(c.normal4, V);
  c.exact_normals = (h.flags & kFlagExactNormals) != 0;
  take(c.tet_vertices, 4 * T);
  take(c.adj, 4 * T);
  take(c.pmt, 4 * T);
  auto where = [](std::uint64_t k) {
    return " at tetrahedron " + std::to_string(k / 4) + ", label " + std::to_string(k % 4);
  };
  for (std::uint64_t k = 0; k < 4 * T; ++k) {
    if (c.tet_vertices[k] < 0 || static_cast<std::uint64_t>(c.tet_vertices[k]) >= V)
      throw FileError(path, "tet_vertices: id " + std::to_string(c.tet_vertices[k]) + " out of range" + where(k));
    if (c.adj[k] < -1 || (c.adj[k] >= 0 && static_cast<std::uint64_t>(c.adj[k]) >= T))
      throw FileError(path, "adj: id " + std::to_string(c.adj[k]) + " out of range" + where(k));
    if (!Perm::is_valid_code(c.pmt[k].code()))
      throw FileError(path, "pmt: byte " + std::to_string(c.pmt[k].code()) + " is not a permutation" + where(k));
  }
  return c;
}

}  // namespace hs
