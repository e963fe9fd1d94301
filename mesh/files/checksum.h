// The checksum of the complex file (docs/DESIGN.md, "The complex file").
#pragma once

#include <cstddef>
#include <cstdint>

namespace hs {

// 64-bit checksum of a byte range: a word-wise multiply-xorshift hash. Not cryptographic: it
// catches damage (truncation, flipped bits), not forgery.
std::uint64_t checksum64(const void* data, std::size_t bytes, std::uint64_t seed = 0x243F6A8885A308D3ull);

}  // namespace hs
