#include "import/sandbox.h"

#include <linux/audit.h>
#include <linux/filter.h>
#include <linux/seccomp.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstring>
#include <fstream>

namespace hs::detail {

std::string forbid_new_programs() {
#if defined(__x86_64__)
  constexpr unsigned kArch = AUDIT_ARCH_X86_64;
#elif defined(__aarch64__)
  constexpr unsigned kArch = AUDIT_ARCH_AARCH64;
#else
  return "no seccomp filter for this architecture";
#endif
  constexpr unsigned kDeny = SECCOMP_RET_ERRNO | (EPERM & SECCOMP_RET_DATA);
  const unsigned nr = offsetof(seccomp_data, nr), arch = offsetof(seccomp_data, arch);
  // clone's flags are its first argument on x86_64 and aarch64 (the low word is enough:
  // CLONE_THREAD is 0x10000).
  const unsigned flags = offsetof(seccomp_data, args);
  sock_filter filter[] = {
      BPF_STMT(BPF_LD | BPF_W | BPF_ABS, arch),
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, kArch, 1, 0),
      BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_KILL_PROCESS),
      BPF_STMT(BPF_LD | BPF_W | BPF_ABS, nr),
#if defined(__x86_64__)
      // The x32 ABI's numbers (bit 30) would pass every test below: kill.
      BPF_JUMP(BPF_JMP | BPF_JGE | BPF_K, 0x40000000u, 0, 1),
      BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_KILL_PROCESS),
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, __NR_fork, 8, 0),
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, __NR_vfork, 7, 0),
#else
      // aarch64 has no fork or vfork; the same test twice keeps the jump offsets below.
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, __NR_execve, 8, 0),
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, __NR_execve, 7, 0),
#endif
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, __NR_execve, 6, 0),
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, __NR_execveat, 5, 0),
      // clone3 passes its flags in memory, out of a filter's reach: ENOSYS makes glibc fall
      // back to clone, whose flags it can see.
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, __NR_clone3, 0, 1),
      BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ERRNO | (ENOSYS & SECCOMP_RET_DATA)),
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, __NR_clone, 0, 3),
      BPF_STMT(BPF_LD | BPF_W | BPF_ABS, flags),
      BPF_JUMP(BPF_JMP | BPF_JSET | BPF_K, CLONE_THREAD, 1, 0),
      BPF_STMT(BPF_RET | BPF_K, kDeny),
      BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ALLOW),
  };
  // The jumps count instructions skipped: fork, vfork, execve and execveat land on kDeny.
  sock_fprog program{static_cast<unsigned short>(sizeof filter / sizeof filter[0]), filter};
  if (::prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0) return std::string("PR_SET_NO_NEW_PRIVS: ") + std::strerror(errno);
  // TSYNC: every thread of the process, should Gmsh have started any.
  if (::syscall(SYS_seccomp, SECCOMP_SET_MODE_FILTER, SECCOMP_FILTER_FLAG_TSYNC, &program) != 0)
    return std::string("seccomp: ") + std::strerror(errno);
  return "";
}

namespace {

char g_remove[3][4096];

void remove_and_exit(int) {
  for (int k = 0; k < 2; ++k)
    if (g_remove[k][0]) ::unlink(g_remove[k]);
  if (g_remove[2][0]) ::rmdir(g_remove[2]);
  ::_exit(1);
}

void keep(int k, const std::string& path) {
  if (path.size() < sizeof g_remove[k]) std::memcpy(g_remove[k], path.c_str(), path.size() + 1);
}

}  // namespace

void die_with_parent_removing(const std::string& file_a, const std::string& file_b, const std::string& folder) {
  keep(0, file_a);
  keep(1, file_b);
  keep(2, folder);
  struct sigaction sa {};
  sa.sa_handler = remove_and_exit;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGTERM, &sa, nullptr);
  ::sigaction(SIGINT, &sa, nullptr);
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
}

std::string limit_memory_to_available() {
#if defined(__SANITIZE_ADDRESS__)
  return "";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return "";
#endif
#endif
  // MemAvailable read here, not by available_memory_bytes(): hyperslice-gmsh links nothing of
  // hyperslice's libraries (import/gmsh_helper.cpp says why).
  std::ifstream f("/proc/meminfo");
  std::string key, unit;
  unsigned long long kib = 0, available = 0;
  while (f >> key >> kib) {
    std::getline(f, unit);
    if (key == "MemAvailable:") available = kib * 1024;
  }
  if (available == 0) return "MemAvailable unknown";
  // Half: hyperslice itself needs as much again for the answer it reads back.
  const rlim_t bytes = static_cast<rlim_t>(std::max(available / 2, 1ull << 30));
  const rlimit limit{bytes, bytes};
  if (::setrlimit(RLIMIT_AS, &limit) != 0) return std::string("RLIMIT_AS: ") + std::strerror(errno);
  return "";
}

void remove_scratch_when_stopped(const std::string& out) {
  const std::size_t slash = out.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "" : out.substr(0, slash);
  const std::size_t base = folder.find_last_of('/');
  const std::string name = base == std::string::npos ? folder : folder.substr(base + 1);
  if (name.rfind("hyperslice-reader-", 0) == 0) die_with_parent_removing(out, folder + "/stderr", folder);
  else ::prctl(PR_SET_PDEATHSIG, SIGTERM);
}

}  // namespace hs::detail
