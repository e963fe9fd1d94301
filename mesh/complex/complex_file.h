// The complex file (.hsc): the flattened complex in a versioned binary format whose arrays are
// the engine's resident form, so that they go to the engine as they lie in the file (docs/DESIGN.md,
// "The complex file").
//
// Layout (little-endian), version 2; every array starts at a multiple of 64 bytes:
//   header, 128 bytes: magic "HSLCPLX\0", u32 version, u32 flags (1 = param, 2 = normal4,
//     4 = the normal4 are the immersion's exact normals, 8 = a graph complex's field),
//     u64 vertices, u64 tetrahedra, u32 provenance bytes, u32 field name bytes (0 without
//     flag 8, 1..4096 with it), f64 field scale (1 without flag 8), u64 file bytes,
//     u8[32] digest (files/digest.h: the tree SHA-256 of every byte after the header),
//     40 bytes of zeros;
//   provenance (UTF-8), field name (UTF-8); position f32[4V]; normal4 f32[4V] (flag 2);
//   param f32[3V] (flag 1); tets i32[4T]; glue u32[4T], the gluings in the device form
//   (neighbour << 5 | permutation index, 0xFFFFFFFF on a boundary facet: kernels/common/tnext.h);
//   owner u8[T], bit e: the tetrahedron owns its local edge e (the first of the edge's ring in
//   tetrahedron order). Zero bytes pad each array to the next multiple of 64; the file ends
//   with the owner bytes. At most 2^27 tetrahedra (the device form's neighbour field).
// Version 1 (48-byte header, u64 checksum, adj i32[4T] and pmt u8[4T] in place of glue and
// owner, no padding) is still read: converted on load, or for good by `hyperslice upgrade`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "complex/complex.h"
#include "complex/validate.h"
#include "complex/validate.h"
#include "files/atomic_file.h"
#include "files/digest.h"

namespace hs {

constexpr std::uint32_t kComplexFileVersion = 2;

struct FileHeader;  // the version 2 header, as it lies in the file (complex_file.cpp)

// A complex file read and checked: its bytes in memory of its own (read, never mapped: a
// mapping of a file that another process can write or truncate would change under the checks),
// the arrays pointed to where they lie. Cheap to copy (the bytes are shared).
class ComplexFile {
 public:
  // Reads `path`: refuses anything but a regular file at once (a FIFO or a device would
  // block); checks magic, version, flags, the text lengths, the size against the header, the
  // zero padding and reserved bytes, and the digest (version 1: its checksum, its index ranges,
  // then converts). Throws FileError naming the file and the field on the first problem. Does
  // not check the complex's structure or invariants: see check_device_structure and
  // open_valid_complex (complex/trusted_file.h).
  // With Arrays::Engine the params (a model's points of P, which no slice reads) are hashed but
  // not kept: param() is null, to_complex() refuses (std::logic_error).
  enum class Arrays { All, Engine };
  static ComplexFile open(const std::string& path, Arrays arrays = Arrays::All);
  // Where a version 2 file's arrays lie, from its header alone: for a reader of some of its rows
  // (a rank of a distributed run, cluster/file_rows.h), which checks the digest over the
  // blocks itself. The header's checks as open makes them (magic, version, flags, counts, the
  // size against the layout); a version 1 file is refused ("upgrade it first").
  struct Layout {
    std::int64_t vertices = 0, tets = 0;
    std::size_t file_bytes = 0, position = 0, normal4 = 0, tet_rows = 0, glue = 0, owner = 0;  // byte offsets
    bool exact_normals = false;
    std::string provenance, field_name;
    double field_scale = 1.0;
    Digest digest{};  // of the body (files/digest.h), as the header states it
    Digest key{};     // as key() would be
  };
  static Layout read_layout(const std::string& path);
  // The same checks on the bytes of a file already in memory (`path` names it in errors).
  static ComplexFile parse(const std::string& path, const char* data, std::size_t bytes);
  // The version 2 image of a complex (what save_complex writes). Throws std::length_error
  // beyond 2^27 tetrahedra, std::invalid_argument for arrays of inconsistent sizes or indices
  // out of range.
  static ComplexFile encode(const TetComplex& c);

  const std::string& path() const { return path_; }
  std::uint32_t version_read() const { return version_read_; }  // 1 for a converted file
  std::int64_t num_vertices() const { return vertices_; }
  std::int64_t num_tets() const { return tets_; }
  std::size_t file_bytes() const { return size_; }
  const std::string& provenance() const { return provenance_; }  // sanitized_utf8
  const std::string& field_name() const { return field_name_; }
  double field_scale() const { return field_scale_; }
  bool exact_normals() const { return exact_normals_; }
  bool has_param() const { return param_at_ != 0; }
  bool is_graph() const { return !field_name_.empty(); }
  // SHA-256 of the header, which holds the digest of the rest: it names every byte of the
  // (version 2) file.
  const Digest& key() const { return key_; }

  // The arrays as they lie in the bytes; null when the file has none (param, normal4).
  const glm::vec4* position() const { return at<glm::vec4>(position_at_); }
  const glm::vec4* normal4() const { return at<glm::vec4>(normal4_at_); }
  const glm::vec3* param() const { return params_left_out_ ? nullptr : at<glm::vec3>(param_at_); }
  const std::int32_t* tets() const { return at<std::int32_t>(tets_at_); }
  const std::uint32_t* glue() const { return at<std::uint32_t>(glue_at_); }
  const std::uint8_t* owner() const { return at<std::uint8_t>(owner_at_); }
  // The arrays for validate() and the engine's guard (complex/validate.h), views of the bytes.
  // Where the params were left out, they were checked as they were read: nonfinite_param is
  // the first vertex whose param is not finite.
  DeviceArrays arrays() const;
  // Keeps the bytes alive (for views that outlive this object).
  std::shared_ptr<const void> bytes() const { return bytes_; }
  const std::uint8_t* data() const { return bytes_.get(); }

  // The complex with its own arrays (adj and pmt unpacked from the gluing words, the owner
  // masks kept). Throws FileError naming the array, the tetrahedron and the label for a vertex
  // id or a gluing word out of range.
  TetComplex to_complex() const;

 private:
  template <class T>
  const T* at(std::size_t offset) const {
    return offset ? reinterpret_cast<const T*>(bytes_.get() + offset) : nullptr;
  }
  static ComplexFile from_bytes(const std::string& path, std::shared_ptr<std::uint8_t> bytes, std::size_t size);
  void lay_out(std::uint32_t flags);
  // The version 2 header's checks (sets the counts and the layout); then, with the body's
  // computed digest, its comparison, the padding, the texts and the key.
  FileHeader check_header(const std::uint8_t* bytes, std::size_t size);
  void finish(const FileHeader& h, const Digest& computed);

  std::string path_;
  std::shared_ptr<const std::uint8_t> bytes_;
  std::size_t size_ = 0;
  std::uint32_t version_read_ = kComplexFileVersion;
  std::int64_t vertices_ = 0, tets_ = 0;
  std::string provenance_, field_name_;
  double field_scale_ = 1.0;
  bool exact_normals_ = false;
  Digest key_{};
  std::size_t text_at_ = 0, position_at_ = 0, normal4_at_ = 0, param_at_ = 0, tets_at_ = 0, glue_at_ = 0,
              owner_at_ = 0, end_ = 0;
  std::uint32_t provenance_bytes_ = 0, field_name_bytes_ = 0;
  bool params_left_out_ = false;
  std::int64_t nonfinite_param_ = -1;  // where the params were left out
};

// Writes the version 2 file by the rules of files/atomic_file.h (into `set` when given).
// Throws FileError when it cannot be written, std::length_error beyond 2^27 tetrahedra.
void save_complex(const TetComplex& c, const std::string& path, OutputSet* set = nullptr);

// ComplexFile::open(path).to_complex(): the complex with its own arrays, not validated.
TetComplex load_complex(const std::string& path);

// ComplexFile::parse(...).to_complex(): the seam the fuzz target drives.
TetComplex parse_complex(const std::string& path, const char* data, std::size_t bytes);

// The trust boundary of every command that uses a complex as a TetComplex:
// open_valid_complex (complex/trusted_file.h), then to_complex(). A complex that breaks an
// invariant is refused with FileError "PATH: not a valid complex: <the first broken invariant>".
// The validation is returned through `validation` when given.
TetComplex load_valid_complex(const std::string& path, Validation* validation = nullptr);

// Recomputes the digest in the header of a version 2 file's bytes after they were changed: for
// the tests and the fuzz target, which craft files whose only fault is the one they mean.
// Precondition: at least the header's 128 bytes.
void reseal_complex_file(char* bytes, std::size_t size);

// `in` with every invalid UTF-8 sequence and every control character replaced by U+FFFD.
std::string sanitized_utf8(const std::string& in);

}  // namespace hs
