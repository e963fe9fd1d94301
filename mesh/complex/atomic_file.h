// Errors about files, and writing a file so that a failure never leaves half of it behind.
#pragma once

#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>

namespace hs {

// An error about a file: what() is "FILE: problem", naming the field where there is one.
class FileError : public std::runtime_error {
 public:
  FileError(const std::string& path, const std::string& problem)
      : std::runtime_error(path + ": " + problem) {}
};

// Writes through `write` to a temporary name beside `path`, then renames it into place, so a
// failure leaves no half-written file. Throws FileError.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace hs
