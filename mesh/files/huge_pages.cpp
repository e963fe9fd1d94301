#include "files/huge_pages.h"

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <new>

namespace hs {

std::shared_ptr<std::uint8_t> allocate_on_huge_pages(std::size_t n) {
  constexpr std::size_t kHuge = std::size_t(2) << 20, kSmall = 128;
  const std::size_t align = n >= kHuge ? kHuge : kSmall;
  const std::size_t bytes = std::max<std::size_t>((n + align - 1) / align * align, align);
  void* p = nullptr;
  if (::posix_memalign(&p, align, bytes) != 0) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE  // not in WebAssembly (the page's slicer)
  if (align == kHuge) ::madvise(p, bytes, MADV_HUGEPAGE);
#endif
  return std::shared_ptr<std::uint8_t>(static_cast<std::uint8_t*>(p), [](std::uint8_t* q) { std::free(q); });
}

}  // namespace hs
