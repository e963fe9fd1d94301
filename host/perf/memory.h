// Peak memory of this process.
#pragma once

#include <cstdint>

namespace hs {

// Peak resident set size of this process so far, in MiB (getrusage's ru_maxrss).
double peak_rss_mib();

// Memory this machine can give a new allocation now (MemAvailable of /proc/meminfo), in bytes;
// 0 when unknown.
std::uint64_t available_memory_bytes();

}  // namespace hs
