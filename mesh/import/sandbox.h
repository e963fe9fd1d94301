// How a reader process (hyperslice-gmsh, hyperslice-vtk) confines itself. For Gmsh it is the
// second wall (the first: only a file with an MSH header reaches it, import/gmsh_reader.cpp):
// Gmsh's .geo language can run programs (SystemCall, Shell). Once a helper has started its
// library, it can start no program: a seccomp filter refuses execve, execveat, fork, vfork and
// every clone that is not a thread. Internal to the helpers.
#pragma once

#include <string>

namespace hs::detail {

// Installs the filter (and PR_SET_NO_NEW_PRIVS, which it needs). Afterwards every attempt to
// start a program fails with EPERM; threads still start. Returns "" or why it could not be
// installed (a kernel without seccomp, an architecture the filter does not know).
std::string forbid_new_programs();

// Asks the kernel for SIGTERM when the parent dies (PR_SET_PDEATHSIG), and on SIGTERM or
// SIGINT removes the files named and then the folder, and exits. The paths are kept as given;
// the handler calls only unlink, rmdir and _exit.
void die_with_parent_removing(const std::string& file_a, const std::string& file_b, const std::string& folder);

// Bounds the helper's address space (RLIMIT_AS) by half the memory the machine has available
// (at least 1 GiB): a file that declares a billion nodes makes the library's allocation fail in
// the helper (reported in one line) instead of swapping the machine. Not under
// AddressSanitizer, whose shadow memory is reserved address space. Returns "" or why not.
std::string limit_memory_to_available();

// die_with_parent_removing for a helper whose answer `out` lies in hyperslice's scratch
// folder (a "hyperslice-reader-*" folder, import/helper_process.h): the answer, the helper's
// stderr and the folder. Elsewhere (a helper run by hand) only the parent's death is asked for.
void remove_scratch_when_stopped(const std::string& out);

}  // namespace hs::detail
