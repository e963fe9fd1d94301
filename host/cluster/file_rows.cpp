#include "cluster/file_rows.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "files/error.h"

namespace hs {

namespace {

std::size_t pread_all(int fd, void* out, std::size_t n, std::size_t offset) {
  std::size_t at = 0;
  while (at < n) {
    const ssize_t r = ::pread(fd, static_cast<char*>(out) + at, n - at, static_cast<off_t>(offset + at));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    at += static_cast<std::size_t>(r);
  }
  return at;
}

constexpr std::size_t kHeaderBytes = 128;

}  // namespace

FileRows::FileRows(const std::string& path, bool non_orientable)
    : path_(path), layout_(ComplexFile::read_layout(path)), non_orientable_(non_orientable) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw FileError(path, std::string("cannot open: ") + std::strerror(errno));
}

FileRows::~FileRows() {
  if (fd_ >= 0) ::close(fd_);
}

void FileRows::read(std::size_t offset, void* out, std::size_t n) const {
  auto* dst = static_cast<std::uint8_t*>(out);
  while (n > 0) {
    const std::size_t chunk = offset / kChunk, within = offset % kChunk, take = std::min(n, kChunk - within);
    auto it = chunks_.find(chunk);
    if (it == chunks_.end()) {
      std::vector<std::uint8_t> bytes;
      if (chunks_.size() >= kKeep) {  // the chunk used longest ago makes room (its buffer reused)
        auto oldest = chunks_.begin();
        for (auto c = chunks_.begin(); c != chunks_.end(); ++c)
          if (c->second.used < oldest->second.used) oldest = c;
        bytes = std::move(oldest->second.bytes);
        chunks_.erase(oldest);
      }
      bytes.resize(kChunk);
      const std::size_t want = std::min(kChunk, layout_.file_bytes - chunk * kChunk);
      if (pread_all(fd_, bytes.data(), want, chunk * kChunk) != want)
        throw FileError(path_, "read failed (the file changed while it was read)");
      it = chunks_.emplace(chunk, Chunk{std::move(bytes), 0}).first;
    }
    it->second.used = ++clock_;
    std::memcpy(dst, it->second.bytes.data() + within, take);
    dst += take;
    offset += take;
    n -= take;
  }
}

void FileRows::tet(std::int64_t t, std::int32_t vertices[4], std::uint32_t glue[4]) const {
  read(layout_.tet_rows + 16 * static_cast<std::size_t>(t), vertices, 16);
  read(layout_.glue + 16 * static_cast<std::size_t>(t), glue, 16);
}

void FileRows::vertex(std::int64_t v, glm::vec4& position, glm::vec4& normal4) const {
  read(layout_.position + 16 * static_cast<std::size_t>(v), &position, 16);
  if (layout_.normal4) read(layout_.normal4 + 16 * static_cast<std::size_t>(v), &normal4, 16);
  else normal4 = glm::vec4(0.0f);
}

std::size_t FileRows::blocks() const {
  return (layout_.file_bytes - kHeaderBytes + kDigestBlockBytes - 1) / kDigestBlockBytes;
}

std::vector<std::pair<std::size_t, Digest>> FileRows::block_digests(std::size_t first, std::size_t step) const {
  std::vector<std::pair<std::size_t, Digest>> out;
  std::vector<std::uint8_t> block(kDigestBlockBytes);
  for (std::size_t b = first; b < blocks(); b += step) {
    const std::size_t lo = kHeaderBytes + b * kDigestBlockBytes, n = std::min(kDigestBlockBytes, layout_.file_bytes - lo);
    if (pread_all(fd_, block.data(), n, lo) != n) throw FileError(path_, "read failed (the file changed while it was read)");
    out.emplace_back(b, sha256(block.data(), n));
  }
  return out;
}

}  // namespace hs
