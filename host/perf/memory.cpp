#include "perf/memory.h"

#include <sys/resource.h>


namespace hs {

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

}  // namespace hs
