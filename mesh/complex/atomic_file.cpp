#include "complex/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace hs {

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  try {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw FileError(path, std::string("cannot open for writing: ") + std::strerror(errno));
    write(f);
    f.flush();
    if (!f) throw FileError(path, "write failed (disk full?)");
    f.close();
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw FileError(path, std::string("cannot rename the temporary file into place: ") + std::strerror(errno));
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

}  // namespace hs
