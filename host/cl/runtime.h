// The OpenCL runtime layer: device choice, context, queue, program builds. RAII throughout
// (opencl.hpp's wrappers); no global state: an engine owns its runtime.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "cl/cl_config.h"
#include "files/error.h"

namespace hs {

struct ClDevice {
  cl::Platform platform;
  cl::Device device;
  std::string description;  // "platform / device (CPU)"
};

// Every device of every platform, in a stable order. Empty when there is no platform.
std::vector<ClDevice> enumerate_cl_devices();

class ClRuntime {
 public:
  // index < 0: PoCL's CPU device if there is one, else the first device. Throws
  // NoOpenClDevice when there is no OpenCL device at all, DeviceError when the index is out
  // of range (files/error.h).
  explicit ClRuntime(int index = -1, bool profiling = false);
  const cl::Context& context() const { return context_; }
  const cl::Device& device() const { return device_; }
  cl::CommandQueue& queue() { return queue_; }
  const std::string& description() const { return description_; }

  // Builds `source` for this device, with `options` and then those of the environment variable
  // HS_CL_BUILD_OPTIONS (for tests that break a build on purpose). On failure throws
  // DeviceError with one line: the device and the build log's first error
  // (first_build_error); nothing is printed.
  cl::Program build(const char* source, const std::string& name, const std::string& options = "") const;

 private:
  cl::Device device_;
  cl::Context context_;
  cl::CommandQueue queue_;
  std::string description_;
};

// The first line of an OpenCL build log that names an error, else its first line.
std::string first_build_error(const std::string& log);

}  // namespace hs
