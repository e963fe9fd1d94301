// Memory on transparent huge pages where the kernel offers them (it does on request here:
// /sys/kernel/mm/transparent_hugepage/enabled is "madvise"): a 2 MiB page is one fault and one
// TLB entry where 4 KiB pages are 512, and faults and TLB misses are what large arrays read in
// scattered order cost most on this VM.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <type_traits>

namespace hs {

// n bytes (at least one), aligned to 2 MiB and advised onto huge pages from 2 MiB on, to 128
// bytes below. Not initialized. Throws std::bad_alloc.
std::shared_ptr<std::uint8_t> allocate_on_huge_pages(std::size_t n);

// A fixed-size array of a trivially copyable T on huge pages, every element set to `fill`.
template <class T>
class HugeArray {
  static_assert(std::is_trivially_copyable_v<T>, "HugeArray holds plain values");

 public:
  HugeArray() = default;
  HugeArray(std::size_t n, T fill) : bytes_(allocate_on_huge_pages(n * sizeof(T))), size_(n) {
    std::fill(data(), data() + n, fill);
  }
  T* data() { return reinterpret_cast<T*>(bytes_.get()); }
  const T* data() const { return reinterpret_cast<const T*>(bytes_.get()); }
  std::size_t size() const { return size_; }
  T& operator[](std::size_t k) { return data()[k]; }
  const T& operator[](std::size_t k) const { return data()[k]; }

 private:
  std::shared_ptr<std::uint8_t> bytes_;
  std::size_t size_ = 0;
};

}  // namespace hs
