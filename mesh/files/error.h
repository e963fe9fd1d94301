// The one root of hyperslice's errors, and the kinds a caller acts on (after Regina's single
// exception root). Every error the libraries throw on purpose is an hs::Error; what() is one
// line that names the file, the field or the argument and the problem. The command line maps
// each kind to its exit status and prefix (host/cli/main.cpp); Backend::Auto acts on
// NoOpenClDevice alone.
//
//   Error
//   +-- FileError        a file that cannot be read or is not what it claims: "FILE: problem",
//   |   |                naming the field where there is one
//   |   +-- OutputError  an output that cannot be written (the path, the folder, the disk)
//   +-- ArgumentError    a value of a parameter or option that is malformed or out of range
//   +-- DeviceError      the OpenCL device failed: a --device that does not exist, a program
//       |                that does not build, an enqueue that fails
//       +-- NoOpenClDevice  no OpenCL platform or device at all
//
// Programming errors (a broken invariant) stay std::logic_error; std::bad_alloc stays itself.
#pragma once

#include <stdexcept>
#include <string>

namespace hs {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "FILE: problem".
class FileError : public Error {
 public:
  FileError(const std::string& file, const std::string& problem) : Error(file + ": " + problem) {}
};

class OutputError : public FileError {
 public:
  using FileError::FileError;
};

class ArgumentError : public Error {
 public:
  using Error::Error;
};

class DeviceError : public Error {
 public:
  using Error::Error;
};

// The one failure Backend::Auto answers by running on the sequential path.
class NoOpenClDevice : public DeviceError {
 public:
  using DeviceError::DeviceError;
};

}  // namespace hs
