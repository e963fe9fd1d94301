#include "engine/cl_path.h"

#include <algorithm>
#include <chrono>

namespace hs {

ClPath::ClPath(int device, bool profile, bool zero_copy)
    : rt_(device, profile),
      profile_(profile),
      zero_copy_(zero_copy && rt_.device().getInfo<CL_DEVICE_TYPE>() == CL_DEVICE_TYPE_CPU) {}

unsigned ClPath::parallelism() const {
  return std::max<cl_uint>(1, rt_.device().getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>());
}

const cl::Program& ClPath::program(const char* file, const char* source) {
  auto it = programs_.find(file);
  if (it == programs_.end()) it = programs_.emplace(file, rt_.build(source, file, "-cl-std=CL1.2")).first;
  return it->second;
}

cl::Kernel& ClPath::kernel(const char* name, const char* file, const char* source, std::size_t params) {
  auto it = kernels_.find(name);
  if (it != kernels_.end()) return it->second;
  cl::Kernel k(program(file, source), name);
  const cl_uint n = k.getInfo<CL_KERNEL_NUM_ARGS>();
  // The program and its generated header come from one source; a mismatch is a build defect.
  if (n != params)
    throw std::logic_error(std::string("kernel ") + name + " takes " + std::to_string(n) +
                           " arguments, its generated signature " + std::to_string(params));
  return kernels_.emplace(name, std::move(k)).first->second;
}

void ClPath::enqueue(cl::Kernel& k, const VpSet& set, const char* stage) {
  const cl::NDRange global(set.padded()), local(set.local);
  if (!profile_) {
    rt_.queue().enqueueNDRangeKernel(k, cl::NullRange, global, local);
    return;
  }
  events_.emplace_back(stage, cl::Event());
  rt_.queue().enqueueNDRangeKernel(k, cl::NullRange, global, local, nullptr, &events_.back().second);
}

void ClPath::begin() {
  host_stages_.clear();
  events_.clear();
}

void ClPath::wait() { rt_.queue().finish(); }

std::vector<StageTime> ClPath::stages() const {
  std::vector<StageTime> out = host_stages_;
  for (const auto& [name, ev] : events_)
    out.push_back({name, 1e-6 * double(ev.getProfilingInfo<CL_PROFILING_COMMAND_END>() -
                                       ev.getProfilingInfo<CL_PROFILING_COMMAND_START>())});
  return out;
}

void ClPath::fail(const cl::Error& e, const char* doing) const {
  throw DeviceError(std::string("OpenCL error in ") + e.what() + " (code " + std::to_string(e.err()) +
                           ") while " + doing + " on " + rt_.description());
}

}  // namespace hs
