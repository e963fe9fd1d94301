// Peak memory of this process.
#pragma once

#include <cstdint>

#include "files/machine.h"

namespace hs {

// Peak resident set size of this process so far, in MiB (getrusage's ru_maxrss).
double peak_rss_mib();

// available_memory_bytes(): files/machine.h.

}  // namespace hs
