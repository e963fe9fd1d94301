#include "files/digest.h"

#include "files/threads.h"

#include <openssl/evp.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace hs {

Digest sha256(const void* data, std::size_t bytes) {
  Digest d{};
  unsigned int n = 0;
  if (EVP_Digest(data, bytes, d.data(), &n, EVP_sha256(), nullptr) != 1 || n != d.size())
    throw std::runtime_error("SHA-256 failed (OpenSSL)");
  return d;
}

Digest tree_digest(const void* data, std::size_t bytes, unsigned threads) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  const std::size_t blocks = (bytes + kDigestBlockBytes - 1) / kDigestBlockBytes;
  std::vector<Digest> part(blocks);
  if (threads == 0) threads = hardware_threads();
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(blocks, 1)));
  // Thread k hashes blocks k, k + threads, ...: interleaved, so each gets its share of a file
  // whose blocks are read from disk in order.
  // A thread must not throw: a failure is recorded and thrown by the caller's thread.
  std::vector<char> failed(threads, 0);
  auto work = [&](unsigned k) {
    try {
      for (std::size_t b = k; b < blocks; b += threads) {
        const std::size_t at = b * kDigestBlockBytes;
        part[b] = sha256(p + at, std::min(kDigestBlockBytes, bytes - at));
      }
    } catch (...) {
      failed[k] = 1;
    }
  };
  on_threads(threads, work);
  if (std::find(failed.begin(), failed.end(), 1) != failed.end()) throw std::runtime_error("SHA-256 failed (OpenSSL)");
  return sha256(part.data(), part.size() * sizeof(Digest));
}

std::string to_hex(const Digest& d) {
  static const char kHex[] = "0123456789abcdef";
  std::string s;
  s.reserve(64);
  for (const std::uint8_t b : d) {
    s += kHex[b >> 4];
    s += kHex[b & 15];
  }
  return s;
}

}  // namespace hs
