// What this machine can give: the memory a new allocation can have now. Every module that
// refuses work beyond the machine (meshing, the readers, the self-check) asks here.
#pragma once

#include <cstdint>

namespace hs {

// Memory this machine can give a new allocation now (MemAvailable of /proc/meminfo), in bytes;
// 0 when unknown.
std::uint64_t available_memory_bytes();

}  // namespace hs
