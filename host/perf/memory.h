// Peak memory of this process.
#pragma once

namespace hs {

// Peak resident set size of this process so far, in MiB (getrusage's ru_maxrss).
double peak_rss_mib();

}  // namespace hs
