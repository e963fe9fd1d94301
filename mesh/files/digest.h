// The content digest of the complex file (docs/DESIGN.md, "The complex file"): SHA-256 over
// the file's body in 4 MiB blocks, the block digests then hashed in order, so that both cores
// hash at once and the result names the bytes as SHA-256 does. Cryptographic: a crafted file
// cannot be made to match a digest it was not computed from, so the digest can key the cache of
// validated files (complex/trusted_file.h).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace hs {

using Digest = std::array<std::uint8_t, 32>;

constexpr std::size_t kDigestBlockBytes = std::size_t(4) << 20;

// The tree digest of `bytes` bytes at `data`: SHA-256 of the concatenated SHA-256 digests of
// its kDigestBlockBytes blocks (the last one shorter; none for an empty range), on up to
// `threads` threads (0: every hardware thread). Deterministic whatever the thread count.
Digest tree_digest(const void* data, std::size_t bytes, unsigned threads = 0);

// SHA-256 of a small byte range (the header of a file, a cache key's parts).
Digest sha256(const void* data, std::size_t bytes);

// Lower-case hexadecimal, 64 characters.
std::string to_hex(const Digest& d);

}  // namespace hs
