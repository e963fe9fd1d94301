#include "complex/complex_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "common/tnext.h"
#include "complex/device_form.h"
#include "complex/trusted_file.h"
#include "files/atomic_file.h"
#include "files/checksum.h"
#include "files/huge_pages.h"
#include "files/threads.h"

namespace hs {

namespace {

constexpr char kMagic[8] = {'H', 'S', 'L', 'C', 'P', 'L', 'X', '\0'};
constexpr std::uint32_t kFlagParam = 1, kFlagNormal4 = 2, kFlagExactNormals = 4, kFlagField = 8;
constexpr std::uint32_t kKnownFlags = kFlagParam | kFlagNormal4 | kFlagExactNormals | kFlagField;
constexpr std::size_t kAlign = 128;
constexpr std::uint64_t kMaxTets = HS_GLUE_MAX_TETS, kMaxVertices = std::uint64_t(1) << 31;

// Version 1, read only.
constexpr std::size_t kHeaderBytesV1 = 48;
struct HeaderV1 {
  char magic[8];
  std::uint32_t version, flags;
  std::uint64_t vertices, tets;
  std::uint32_t provenance_bytes, field_name_bytes;
  std::uint64_t checksum;
};
static_assert(sizeof(HeaderV1) == kHeaderBytesV1, "version 1 header layout");

constexpr std::size_t kHeaderBytes = 128;

}  // namespace

struct FileHeader {
  char magic[8];
  std::uint32_t version, flags;
  std::uint64_t vertices, tets;
  std::uint32_t provenance_bytes, field_name_bytes;
  double field_scale;
  std::uint64_t file_bytes;
  std::uint8_t digest[32];
  std::uint8_t reserved[40];
};
static_assert(sizeof(FileHeader) == kHeaderBytes, "header layout");

namespace {

std::size_t aligned(std::size_t n) { return (n + kAlign - 1) / kAlign * kAlign; }

std::string where(std::uint64_t k) {
  return " at tetrahedron " + std::to_string(k / 4) + ", label " + std::to_string(k % 4);
}

// A field scale the isovalues can divide by: a normal number whose inverse is finite (T = w /
// K): a subnormal K such as 5e-324 would make every isovalue infinite.
void check_field_scale(const std::string& path, double k) {
  if (!std::isnormal(k) || !std::isfinite(1.0 / k) || std::fabs(k) > 1e30) {
    std::ostringstream o;
    o << k;
    throw FileError(path, "field scale: " + o.str() + ", must be a normal number of magnitude at most 1e30");
  }
}

// The header fields both versions share: known flags that agree, the field name's length, the
// provenance's, the counts (at most 2^27 tetrahedra, the packed gluing word's limit, for a
// version 1 file too: it is converted).
void check_flags_and_counts(const std::string& path, std::uint32_t flags, std::uint32_t field_name_bytes,
                            std::uint32_t provenance_bytes, std::uint64_t vertices, std::uint64_t tets) {
  if (flags & ~kKnownFlags) throw FileError(path, "flags: unknown bits set");
  if ((flags & kFlagExactNormals) && !(flags & kFlagNormal4)) throw FileError(path, "flags: exact normals without normals");
  if (!(flags & kFlagField) && field_name_bytes != 0)
    throw FileError(path, "field name: " + std::to_string(field_name_bytes) + " bytes, must be 0 without a field (flag 8)");
  if ((flags & kFlagField) && (field_name_bytes == 0 || field_name_bytes > 4096))
    throw FileError(path, "field name: " + std::to_string(field_name_bytes) + " bytes, must be 1..4096");
  if (provenance_bytes > (1u << 20))
    throw FileError(path, "provenance: " + std::to_string(provenance_bytes) + " bytes, more than 1 MiB");
  if (vertices > kMaxVertices || tets > kMaxTets)
    throw FileError(path, "counts: " + std::to_string(vertices) + " vertices, " + std::to_string(tets) +
                              " tetrahedra, beyond what this format holds (2^31, 2^27)");
}

// A version 1 file's complex (its checksum, sizes and index ranges checked).
TetComplex parse_v1(const std::string& path, const char* data, std::size_t bytes);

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


void ComplexFile::lay_out(std::uint32_t flags) {
  const std::uint64_t V = static_cast<std::uint64_t>(vertices_), T = static_cast<std::uint64_t>(tets_);
  std::size_t at = kHeaderBytes;
  text_at_ = at;
  at = aligned(at + provenance_bytes_ + field_name_bytes_);
  position_at_ = at;
  at = aligned(at + 16 * V);
  normal4_at_ = (flags & kFlagNormal4) ? at : 0;
  if (flags & kFlagNormal4) at = aligned(at + 16 * V);
  param_at_ = (flags & kFlagParam) ? at : 0;
  if (flags & kFlagParam) at = aligned(at + 12 * V);
  tets_at_ = at;
  at = aligned(at + 16 * T);
  glue_at_ = at;
  at = aligned(at + 16 * T);
  owner_at_ = at;
  end_ = at + T;
}

ComplexFile ComplexFile::encode(const TetComplex& c) {
  const std::int64_t V = c.num_vertices(), T = c.num_tets();
  if (static_cast<std::uint64_t>(T) > kMaxTets) throw std::length_error("more than 2^27 tetrahedra do not fit the complex file");
  if (c.tet_vertices.size() != 4 * static_cast<std::size_t>(T) || c.adj.size() != c.tet_vertices.size() ||
      c.pmt.size() != c.tet_vertices.size() || (c.has_param() && c.param.size() != c.position.size()) ||
      (!c.normal4.empty() && c.normal4.size() != c.position.size()))
    throw std::invalid_argument("encoding a complex whose arrays have inconsistent sizes");
  for (std::size_t k = 0; k < c.adj.size(); ++k)
    if (c.tet_vertices[k] < 0 || c.tet_vertices[k] >= V || c.adj[k] < -1 || c.adj[k] >= T ||
        !Perm::is_valid_code(c.pmt[k].code()))
      throw std::invalid_argument("encoding a complex with an index out of range" + where(k));
  ComplexFile f;
  f.vertices_ = V;
  f.tets_ = T;
  f.provenance_ = c.provenance;
  f.field_name_ = c.field_name;
  f.field_scale_ = c.is_graph() ? c.field_scale : 1.0;
  f.exact_normals_ = c.exact_normals && !c.normal4.empty();
  f.provenance_bytes_ = static_cast<std::uint32_t>(c.provenance.size());
  f.field_name_bytes_ = static_cast<std::uint32_t>(c.field_name.size());
  const std::uint32_t flags = (c.has_param() ? kFlagParam : 0) | (c.normal4.empty() ? 0 : kFlagNormal4) |
                              (f.exact_normals_ ? kFlagExactNormals : 0) | (c.is_graph() ? kFlagField : 0);
  f.lay_out(flags);
  f.size_ = f.end_;
  std::shared_ptr<std::uint8_t> bytes = allocate_on_huge_pages(f.size_);
  std::uint8_t* b = bytes.get();
  std::memset(b, 0, f.size_);
  std::memcpy(b + f.text_at_, c.provenance.data(), c.provenance.size());
  std::memcpy(b + f.text_at_ + c.provenance.size(), c.field_name.data(), c.field_name.size());
  std::memcpy(b + f.position_at_, c.position.data(), 16 * static_cast<std::size_t>(V));
  if (f.normal4_at_) std::memcpy(b + f.normal4_at_, c.normal4.data(), 16 * static_cast<std::size_t>(V));
  if (f.param_at_) std::memcpy(b + f.param_at_, c.param.data(), 12 * static_cast<std::size_t>(V));
  std::memcpy(b + f.tets_at_, c.tet_vertices.data(), 16 * static_cast<std::size_t>(T));
  auto* glue = reinterpret_cast<std::uint32_t*>(b + f.glue_at_);
  for (std::size_t k = 0; k < c.adj.size(); ++k) glue[k] = hs_glue_pack(c.adj[k], c.pmt[k].code());
  // The owners from the rings, whatever c.owner_mask says (it may predate a change to c).
  auto* owner = b + f.owner_at_;
  DeviceArrays arrays;
  arrays.vertices = V;
  arrays.tets = T;
  arrays.position = reinterpret_cast<const glm::vec4*>(b + f.position_at_);
  arrays.tet_vertices = reinterpret_cast<const std::int32_t*>(b + f.tets_at_);
  arrays.glue = glue;
  if (T > 0 && check_device_structure(arrays).ok) {
    const std::vector<std::uint8_t> o = edge_owner_masks(T, glue);
    std::memcpy(owner, o.data(), o.size());
  }  // else zeros: the complex is refused by the structural check before any owner is read
  FileHeader h{};
  std::memcpy(h.magic, kMagic, 8);
  h.version = kComplexFileVersion;
  h.flags = flags;
  h.vertices = static_cast<std::uint64_t>(V);
  h.tets = static_cast<std::uint64_t>(T);
  h.provenance_bytes = f.provenance_bytes_;
  h.field_name_bytes = f.field_name_bytes_;
  h.field_scale = f.field_scale_;
  h.file_bytes = f.size_;
  const Digest d = tree_digest(b + kHeaderBytes, f.size_ - kHeaderBytes);
  std::memcpy(h.digest, d.data(), d.size());
  std::memcpy(b, &h, sizeof h);
  f.key_ = sha256(&h, sizeof h);
  f.bytes_ = std::move(bytes);
  return f;
}

namespace {

// Reads n bytes at `offset` of fd (pread: the threads share the descriptor); returns what it
// read, less than n only at the file's end.
std::size_t read_at(const std::string& path, int fd, std::uint8_t* dst, std::size_t n, std::size_t offset) {
  std::size_t at = 0;
  while (at < n) {
    const ssize_t r = ::pread(fd, dst + at, std::min<std::size_t>(n - at, std::size_t(1) << 30),
                              static_cast<off_t>(offset + at));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) throw FileError(path, std::string("read failed: ") + std::strerror(errno));
    if (r == 0) break;
    at += static_cast<std::size_t>(r);
  }
  return at;
}

// A file opened for reading: its descriptor (closed with it), size, and first bytes (up to the
// header's) with the version they name (0 without the magic). Refuses anything but a regular
// file at once (a FIFO or a device would block).
struct OpenedFile {
  int fd = -1;
  std::size_t size = 0, head_bytes = 0;
  std::uint8_t head[kHeaderBytes] = {};
  std::uint32_t version = 0;

  explicit OpenedFile(const std::string& path) {
    fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) throw FileError(path, std::string("cannot open: ") + std::strerror(errno));
    try {  // a constructor that throws runs no destructor: the descriptor is closed here
      struct stat st {};
      if (::fstat(fd, &st) != 0) throw FileError(path, std::string("cannot open: ") + std::strerror(errno));
      if (!S_ISREG(st.st_mode)) throw FileError(path, std::string("not a regular file (") + file_kind(st.st_mode) + ")");
      size = static_cast<std::size_t>(st.st_size);
      head_bytes = read_at(path, fd, head, std::min(size, kHeaderBytes), 0);
    } catch (...) {
      ::close(fd);
      throw;
    }
    if (head_bytes >= 12 && std::memcmp(head, kMagic, 8) == 0) std::memcpy(&version, head + 8, 4);
  }
  ~OpenedFile() { ::close(fd); }
  OpenedFile(const OpenedFile&) = delete;
  OpenedFile& operator=(const OpenedFile&) = delete;
};

}  // namespace

ComplexFile ComplexFile::open(const std::string& path, Arrays arrays) {
  const OpenedFile opened(path);
  const int fd = opened.fd;
  const std::size_t size = opened.size;
  const std::uint8_t* head = opened.head;
  if (opened.version != kComplexFileVersion || size < kHeaderBytes) {
    // Version 1 (converted), or a file the header check refuses: read whole, as parse() does.
    std::shared_ptr<std::uint8_t> bytes = allocate_on_huge_pages(size);
    if (read_at(path, fd, bytes.get(), size, 0) != size) throw FileError(path, "read failed (the file changed while it was read)");
    return from_bytes(path, std::move(bytes), size);
  }
  ComplexFile f;
  f.path_ = path;
  const FileHeader h = f.check_header(head, size);
  std::shared_ptr<std::uint8_t> bytes = allocate_on_huge_pages(size);
  std::uint8_t* b = bytes.get();
  std::memcpy(b, head, kHeaderBytes);
  // Left out (hashed, not kept): the params and their padding, which the engine never reads;
  // their pages of the buffer are never touched, so never allocated.
  std::size_t skip_lo = 0, skip_hi = 0;
  if (arrays == Arrays::Engine && f.param_at_) skip_lo = f.param_at_, skip_hi = f.tets_at_;
  f.params_left_out_ = skip_hi > skip_lo;
  // Both cores read and hash at once, each its own 4 MiB blocks of the body; a block that holds
  // left-out bytes is read into a scratch block, hashed there, and the rest copied into place.
  const std::size_t body = size - kHeaderBytes, blocks = (body + kDigestBlockBytes - 1) / kDigestBlockBytes;
  std::vector<Digest> part(blocks);
  const unsigned threads = static_cast<unsigned>(std::min<std::size_t>(hardware_threads(), std::max<std::size_t>(blocks, 1)));
  std::vector<std::string> failure(threads);
  std::vector<std::int64_t> nonfinite(threads, -1);
  const std::size_t params_end = f.param_at_ + 12 * static_cast<std::size_t>(f.vertices_);
  auto work = [&](unsigned k) {
    std::unique_ptr<std::uint8_t[]> scratch;
    try {
      for (std::size_t blk = k; blk < blocks; blk += threads) {
        const std::size_t lo = kHeaderBytes + blk * kDigestBlockBytes, n = std::min(kDigestBlockBytes, size - lo);
        const bool touches = lo < skip_hi && lo + n > skip_lo;
        std::uint8_t* dst = b + lo;
        if (touches) {
          if (!scratch) scratch.reset(new std::uint8_t[kDigestBlockBytes]);
          dst = scratch.get();
        }
        if (read_at(path, fd, dst, n, lo) != n) throw FileError(path, "read failed (the file changed while it was read)");
        part[blk] = sha256(dst, n);
        if (touches) {
          // The params left out are still checked (validation reads them from here): floats at
          // offsets that are multiples of 4, as the block's start and the array's are.
          for (std::size_t at = std::max(lo, skip_lo); nonfinite[k] < 0 && at + 4 <= std::min(lo + n, params_end); at += 4) {
            float x;
            std::memcpy(&x, dst + (at - lo), 4);
            if (!std::isfinite(x)) nonfinite[k] = static_cast<std::int64_t>((at - f.param_at_) / 12);
          }
          if (lo < skip_lo) std::memcpy(b + lo, dst, skip_lo - lo);
          if (lo + n > skip_hi) std::memcpy(b + skip_hi, dst + (skip_hi - lo), lo + n - skip_hi);
        }
      }
    } catch (const std::exception& e) {
      failure[k] = e.what();
    }
  };
  on_threads(threads, work);
  for (const std::string& e : failure)
    if (!e.empty()) throw FileError(path, "read failed: " + e);
  for (const std::int64_t v : nonfinite)
    if (v >= 0 && (f.nonfinite_param_ < 0 || v < f.nonfinite_param_)) f.nonfinite_param_ = v;
  f.bytes_ = std::move(bytes);
  f.finish(h, sha256(part.data(), part.size() * sizeof(Digest)));
  return f;
}

ComplexFile::Layout ComplexFile::read_layout(const std::string& path) {
  const OpenedFile opened(path);
  const int fd = opened.fd;
  if (opened.version == 1) throw FileError(path, "version 1: upgrade it first ('hyperslice upgrade FILE')");
  ComplexFile f;
  f.path_ = path;
  const std::size_t size = opened.size;
  const FileHeader h = f.check_header(opened.head, size);
  Layout l;
  l.vertices = f.vertices_;
  l.tets = f.tets_;
  l.file_bytes = size;
  l.position = f.position_at_;
  l.normal4 = f.normal4_at_;
  l.tet_rows = f.tets_at_;
  l.glue = f.glue_at_;
  l.owner = f.owner_at_;
  l.exact_normals = (h.flags & kFlagExactNormals) != 0;
  std::string text(h.provenance_bytes + h.field_name_bytes, '\0');
  if (read_at(path, fd, reinterpret_cast<std::uint8_t*>(text.data()), text.size(), f.text_at_) != text.size())
    throw FileError(path, "read failed (the file changed while it was read)");
  l.provenance = sanitized_utf8(text.substr(0, h.provenance_bytes));
  if (h.flags & kFlagField) {
    l.field_name = sanitized_utf8(text.substr(h.provenance_bytes));
    l.field_scale = h.field_scale;
  }
  std::memcpy(l.digest.data(), h.digest, l.digest.size());
  l.key = sha256(&h, sizeof h);
  return l;
}

ComplexFile ComplexFile::parse(const std::string& path, const char* data, std::size_t bytes) {
  std::shared_ptr<std::uint8_t> copy = allocate_on_huge_pages(bytes);
  if (bytes) std::memcpy(copy.get(), data, bytes);
  return from_bytes(path, std::move(copy), bytes);
}

FileHeader ComplexFile::check_header(const std::uint8_t* b, std::size_t size) {
  const std::string& path = path_;
  if (size < 8 || std::memcmp(b, kMagic, 8) != 0) throw FileError(path, "magic: not a hyperslice complex file");
  if (size < kHeaderBytes)
    throw FileError(path, "truncated: " + std::to_string(size) + " bytes, shorter than the header");
  FileHeader h{};
  std::memcpy(&h, b, sizeof h);
  if (h.version != kComplexFileVersion)
    throw FileError(path, "version: " + std::to_string(h.version) + ", this build reads versions 1 and " +
                              std::to_string(kComplexFileVersion));
  check_flags_and_counts(path, h.flags, h.field_name_bytes, h.provenance_bytes, h.vertices, h.tets);
  if (h.flags & kFlagField) check_field_scale(path, h.field_scale);
  else if (h.field_scale != 1.0) throw FileError(path, "field scale: must be 1 without a field (flag 8)");
  for (const std::uint8_t r : h.reserved)
    if (r != 0) throw FileError(path, "reserved: header bytes 88..127 must be zero");
  vertices_ = static_cast<std::int64_t>(h.vertices);
  tets_ = static_cast<std::int64_t>(h.tets);
  provenance_bytes_ = h.provenance_bytes;
  field_name_bytes_ = h.field_name_bytes;
  lay_out(h.flags);
  if (h.file_bytes != size || size != end_) {
    if (size < end_)
      throw FileError(path, "truncated: " + std::to_string(size) + " bytes, the header promises " + std::to_string(end_));
    if (size > end_) throw FileError(path, "size: " + std::to_string(size - end_) + " unexpected bytes after the data");
    throw FileError(path, "file bytes: the header says " + std::to_string(h.file_bytes) + ", the layout gives " +
                              std::to_string(end_));
  }
  size_ = size;
  return h;
}

void ComplexFile::finish(const FileHeader& h, const Digest& computed) {
  const std::string& path = path_;
  if (std::memcmp(computed.data(), h.digest, computed.size()) != 0)
    throw FileError(path, "digest: the data does not match its digest (the file is damaged)");
  const std::uint8_t* b = bytes_.get();
  // The padding is zero: no bytes that no reader looks at (a place to hide data in). The
  // params' padding was hashed but not kept when they were left out.
  const std::size_t ends[] = {text_at_ + provenance_bytes_ + field_name_bytes_, position_at_ + 16 * std::size_t(vertices_),
                              normal4_at_ ? normal4_at_ + 16 * std::size_t(vertices_) : 0,
                              param_at_ ? param_at_ + 12 * std::size_t(vertices_) : 0,
                              tets_at_ + 16 * std::size_t(tets_), glue_at_ + 16 * std::size_t(tets_)};
  for (const std::size_t e : ends) {
    if (params_left_out_ && e == param_at_ + 12 * std::size_t(vertices_)) continue;
    for (std::size_t k = e; e && k < aligned(e); ++k)
      if (b[k] != 0) throw FileError(path, "padding: byte " + std::to_string(k) + " is not zero");
  }
  provenance_ = sanitized_utf8(std::string(reinterpret_cast<const char*>(b + text_at_), h.provenance_bytes));
  if (h.flags & kFlagField) {
    field_name_ = sanitized_utf8(
        std::string(reinterpret_cast<const char*>(b + text_at_ + h.provenance_bytes), h.field_name_bytes));
    field_scale_ = h.field_scale;
  }
  exact_normals_ = (h.flags & kFlagExactNormals) != 0;
  key_ = sha256(&h, sizeof h);
}

ComplexFile ComplexFile::from_bytes(const std::string& path, std::shared_ptr<std::uint8_t> bytes, std::size_t size) {
  std::uint32_t version = 0;
  if (size >= 12 && std::memcmp(bytes.get(), kMagic, 8) == 0) std::memcpy(&version, bytes.get() + 8, 4);
  if (version == 1) {
    ComplexFile f = encode(parse_v1(path, reinterpret_cast<const char*>(bytes.get()), size));
    f.path_ = path;
    f.version_read_ = 1;
    return f;
  }
  ComplexFile f;
  f.path_ = path;
  f.bytes_ = bytes;
  const FileHeader h = f.check_header(bytes.get(), size);
  f.finish(h, tree_digest(bytes.get() + kHeaderBytes, size - kHeaderBytes));
  return f;
}

DeviceArrays ComplexFile::arrays() const {
  DeviceArrays d;
  d.vertices = vertices_;
  d.tets = tets_;
  d.position = position();
  d.normal4 = normal4();
  d.param = param();
  d.nonfinite_param = params_left_out_ ? nonfinite_param_ : -1;
  d.tet_vertices = tets();
  d.glue = glue();
  d.owner_mask = owner();
  return d;
}

TetComplex ComplexFile::to_complex() const {
  TetComplex c;
  const std::size_t V = static_cast<std::size_t>(vertices_), T = static_cast<std::size_t>(tets_);
  c.position.assign(position(), position() + V);
  if (param()) c.param.assign(param(), param() + V);
  if (normal4()) c.normal4.assign(normal4(), normal4() + V);
  c.exact_normals = exact_normals_;
  c.tet_vertices.assign(tets(), tets() + 4 * T);
  c.adj.resize(4 * T);
  c.pmt.resize(4 * T);
  const std::uint32_t* g = glue();
  if (params_left_out_) throw std::logic_error(path_ + ": opened for the engine, without its params");
  for (std::size_t k = 0; k < 4 * T; ++k) {
    if (c.tet_vertices[k] < 0 || static_cast<std::size_t>(c.tet_vertices[k]) >= V)
      throw FileError(path_, "tets: id " + std::to_string(c.tet_vertices[k]) + " out of range" + where(k));
    const std::uint32_t w = g[k];
    if (w != HS_GLUE_BOUNDARY && ((w >> 5) >= T || (w & 31u) >= 24u))
      throw FileError(path_, "glue: word " + std::to_string(w) + " names no tetrahedron and permutation" + where(k));
    c.adj[k] = hs_glue_tet(w);
    c.pmt[k] = w == HS_GLUE_BOUNDARY ? Perm() : Perm::from_index(w & 31u);
  }
  c.owner_mask.assign(owner(), owner() + T);
  c.provenance = provenance_;
  c.field_name = field_name_;
  c.field_scale = field_scale_;
  return c;
}

void save_complex(const TetComplex& c, const std::string& path, OutputSet* set) {
  const ComplexFile f = ComplexFile::encode(c);
  write_output(path, [&](std::ostream& o) {
    o.write(reinterpret_cast<const char*>(f.data()), static_cast<std::streamsize>(f.file_bytes()));
  }, set);
}

void reseal_complex_file(char* bytes, std::size_t size) {
  const Digest d = tree_digest(bytes + kHeaderBytes, size - kHeaderBytes);
  std::memcpy(bytes + offsetof(FileHeader, digest), d.data(), d.size());
}

TetComplex load_complex(const std::string& path) { return ComplexFile::open(path).to_complex(); }

TetComplex parse_complex(const std::string& path, const char* data, std::size_t bytes) {
  return ComplexFile::parse(path, data, bytes).to_complex();
}

TetComplex load_valid_complex(const std::string& path, Validation* validation) {
  const TrustedFile t = open_valid_complex(path);
  if (validation) *validation = t.validation;
  return t.file.to_complex();
}

namespace {

TetComplex parse_v1(const std::string& path, const char* data, std::size_t bytes) {
  const std::uint64_t size = bytes;
  HeaderV1 h{};
  if (size < kHeaderBytesV1) throw FileError(path, "truncated: " + std::to_string(size) + " bytes, shorter than the header");
  std::memcpy(&h, data, sizeof h);
  if (std::memcmp(h.magic, kMagic, 8) != 0) throw FileError(path, "magic: not a hyperslice complex file");
  check_flags_and_counts(path, h.flags, h.field_name_bytes, h.provenance_bytes, h.vertices, h.tets);
  const std::uint64_t V = h.vertices, T = h.tets;
  const std::uint64_t field_bytes = (h.flags & kFlagField) ? h.field_name_bytes + 8ull : 0;
  const std::uint64_t expected = kHeaderBytesV1 + h.provenance_bytes + field_bytes + 16 * V +
                                 ((h.flags & kFlagParam) ? 12 * V : 0) +
                                 ((h.flags & kFlagNormal4) ? 16 * V : 0) + 16 * T + 16 * T + 4 * T;
  if (size < expected)
    throw FileError(path, "truncated: " + std::to_string(size) + " bytes, the header promises " + std::to_string(expected));
  if (size > expected)
    throw FileError(path, "size: " + std::to_string(size - expected) + " unexpected bytes after the data");
  const char* body = data + kHeaderBytesV1;
  if (checksum64(body, size - kHeaderBytesV1) != h.checksum)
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

}  // namespace

}  // namespace hs
