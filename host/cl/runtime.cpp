#include "cl/runtime.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include <sstream>
#include <stdexcept>

namespace hs {

std::vector<ClDevice> enumerate_cl_devices() {
  std::vector<ClDevice> out;
  std::vector<cl::Platform> platforms;
  try {
    cl::Platform::get(&platforms);
  } catch (const cl::Error&) {
    return out;  // no ICD or no platform
  }
  for (const auto& p : platforms) {
    std::vector<cl::Device> devices;
    try {
      p.getDevices(CL_DEVICE_TYPE_ALL, &devices);
    } catch (const cl::Error&) {
      continue;
    }
    for (const auto& d : devices) {
      const cl_device_type type = d.getInfo<CL_DEVICE_TYPE>();
      const std::string kind = type & CL_DEVICE_TYPE_GPU ? "GPU" : type & CL_DEVICE_TYPE_CPU ? "CPU" : "other";
      out.push_back({p, d, p.getInfo<CL_PLATFORM_NAME>() + " / " + d.getInfo<CL_DEVICE_NAME>() + " (" + kind + ")"});
    }
  }
  return out;
}

ClRuntime::ClRuntime(int index, bool profiling) {
  const std::vector<ClDevice> all = enumerate_cl_devices();
  if (all.empty())
    throw NoOpenClDevice("no OpenCL platform or device found (install pocl-opencl-icd, or use --backend serial)");
  std::size_t pick = 0;
  if (index >= 0) {
    if (static_cast<std::size_t>(index) >= all.size())
      throw DeviceError("--device " + std::to_string(index) + ": there are only " +
                               std::to_string(all.size()) + " OpenCL devices (see --device list)");
    pick = static_cast<std::size_t>(index);
  } else {
    for (std::size_t i = 0; i < all.size(); ++i)
      if (all[i].description.find("Portable Computing Language") != std::string::npos &&
          (all[i].device.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_CPU)) {
        pick = i;
        break;
      }
  }
  device_ = all[pick].device;
  description_ = all[pick].description;
  context_ = cl::Context(device_);
  queue_ = cl::CommandQueue(context_, device_, profiling ? CL_QUEUE_PROFILING_ENABLE : 0);
}

std::string first_build_error(const std::string& log) {
  // The compiler's first complaint is the one to fix; the rest often follows from it. The
  // program's source is never echoed (it is ours, and 750 lines).
  std::istringstream in(log);
  std::string line, first;
  while (std::getline(in, line)) {
    if (first.empty() && !line.empty()) first = line;
    if (line.find("error") != std::string::npos) return line;
  }
  return first.empty() ? "(no build log)" : first;
}

namespace {

// PoCL's compiler writes its diagnostic count ("1 error generated.") to the process's stderr;
// the build log holds the diagnostics themselves, and the error names the first. So stderr
// goes to /dev/null for the length of a build (and comes back however the build ends).
class StderrSilenced {
 public:
  StderrSilenced() {
    std::fflush(stderr);
    saved_ = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved_ >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
    if (null >= 0) ::close(null);
  }
  ~StderrSilenced() {
    std::fflush(stderr);
    if (saved_ >= 0) {
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
    }
  }
  StderrSilenced(const StderrSilenced&) = delete;
  StderrSilenced& operator=(const StderrSilenced&) = delete;

 private:
  int saved_ = -1;
};

}  // namespace

cl::Program ClRuntime::build(const char* source, const std::string& name, const std::string& options) const {
  cl::Program program(context_, std::string(source));
  std::string all = options;
  if (const char* extra = std::getenv("HS_CL_BUILD_OPTIONS")) all += std::string(" ") + extra;
  try {
    const StderrSilenced quiet;
    program.build({device_}, all.c_str());
  } catch (const cl::Error&) {
    const std::string log = program.getBuildInfo<CL_PROGRAM_BUILD_LOG>(device_);
    throw DeviceError("OpenCL build of " + name + " failed on " + description_ + ": " + first_build_error(log));
  }
  return program;
}

}  // namespace hs
