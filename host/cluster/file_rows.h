// The rows of a complex file read as a rank asks for them (cluster/share.h): its own
// tetrahedra, its ghost layer and their vertices, in chunks of 64 KiB of which it keeps the 512
// used last (32 MiB), never the whole arrays;
// and the digests of a share of the file's blocks, so that the ranks together check the
// file's digest while each reads a part of it.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "cluster/share.h"
#include "complex/complex_file.h"

namespace hs {

class FileRows final : public ComplexRows {
 public:
  // Opens a version 2 file and reads its header (ComplexFile::read_layout; throws FileError as
  // that does). `non_orientable`: of the whole complex, as its validation found it.
  FileRows(const std::string& path, bool non_orientable);
  ~FileRows() override;
  FileRows(const FileRows&) = delete;
  FileRows& operator=(const FileRows&) = delete;

  const ComplexFile::Layout& layout() const { return layout_; }
  std::int64_t num_tets() const override { return layout_.tets; }
  std::int64_t num_vertices() const override { return layout_.vertices; }
  // Throws FileError for a read that fails or comes short (the file changed).
  void tet(std::int64_t t, std::int32_t vertices[4], std::uint32_t glue[4]) const override;
  void vertex(std::int64_t v, glm::vec4& position, glm::vec4& normal4) const override;
  bool exact_normals() const override { return layout_.exact_normals; }
  bool non_orientable() const override { return non_orientable_; }

  // The SHA-256 of body blocks first, first + step, ... (files/digest.h's blocks), read from
  // the file one block at a time.
  std::vector<std::pair<std::size_t, Digest>> block_digests(std::size_t first, std::size_t step) const;
  std::size_t blocks() const;
  // Bytes of rows held now (the chunks kept).
  std::size_t bytes_held() const { return chunks_.size() * kChunk; }

 private:
  static constexpr std::size_t kChunk = 64 * 1024, kKeep = 512;
  struct Chunk {
    std::vector<std::uint8_t> bytes;
    std::uint64_t used = 0;
  };
  void read(std::size_t offset, void* out, std::size_t n) const;

  std::string path_;
  int fd_ = -1;
  ComplexFile::Layout layout_;
  bool non_orientable_ = false;
  mutable std::unordered_map<std::size_t, Chunk> chunks_;
  mutable std::uint64_t clock_ = 0;
};

}  // namespace hs
