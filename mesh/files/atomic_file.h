// Errors about files, and writing outputs safely: a failure never leaves half a file or a
// temporary behind, and nothing that is not a regular file is ever replaced.
//
// The rules, for a target PATH (symbolic links followed, so a link stays a link and its target
// is what gets written):
//  - absent, or a regular file we may write: written to a temporary in the same folder, then
//    renamed over PATH; an existing file keeps its permissions (and owner, where we may set
//    it), a new one gets 0666 less the umask;
//  - a regular file without any write permission bit: refused ("read-only");
//  - a character device or a FIFO (/dev/null, a pipe, /dev/stdout): written through, never
//    replaced; a FIFO nobody reads is refused after 10 s instead of blocking;
//  - a symbolic link in a sticky world-writable folder (/tmp) whose owner is neither the
//    user nor the folder's owner: refused (the kernel's protected_symlinks rule);
//  - two outputs of one OutputSet that are the same file: refused;
//  - a directory, a block device or a socket: refused;
//  - a folder that does not exist or cannot be written: refused (folders are never created
//    here; OutputFolder makes the one folder of a multi-file output).
// A write error (disk full, file-size limit) is reported as FileError and the temporary is
// removed; so is it when SIGINT, SIGTERM or SIGHUP stops the run (signal_cleanup.h). The temporary's name is short (".hs-XXXXXX" beside the target), so it never makes
// a valid name too long.
#pragma once

#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "files/error.h"
#include "files/signal_cleanup.h"

namespace hs {

using FileWriter = std::function<void(std::ostream&)>;

// Checks that PATH may be written by the rules above, without writing. Throws OutputError
// naming PATH and the reason.
void check_output_path(const std::string& path);

// Whether A and B, checked by the rules above, are one file (the same device and inode, or
// for files still to be made the same real folder and name). Throws OutputError as
// check_output_path does.
bool same_file(const std::string& a, const std::string& b);

// Writes one file by the rules above. Throws OutputError.
void write_file_atomically(const std::string& path, const FileWriter& write);

// Several outputs that land together or not at all: each add() checks its target and writes
// a temporary beside it; commit() renames them all into place. Destroyed without commit()
// (an error on the way), it removes every temporary, so none of the new files appear. A
// character device or FIFO target is written through at add() (it cannot be taken back).
class OutputSet {
 public:
  OutputSet() = default;
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  ~OutputSet();

  // Throws OutputError (the target breaks a rule, or the write fails).
  void add(const std::string& path, const FileWriter& write);
  // Throws OutputError when a rename fails; the files renamed before it stay.
  void commit();

 private:
  struct Staged {
    std::string temporary;  // "" for a pipe or device written through
    std::string target, shown, identity;
    RemoveOnSignal guard;   // the temporary, removed should a signal stop the run
  };
  std::vector<Staged> staged_;
};

// The folder of a multi-file output (a sweep's frames, the demo's plates): an existing
// writable folder, or a new one whose parent exists (folders are made one level deep, as
// mkdir does, never a whole missing path). The constructor checks; create() makes it when
// needed; destroyed before keep(), a folder it made is removed again if it is empty, so a
// failed run leaves nothing new behind.
class OutputFolder {
 public:
  // Throws OutputError naming the folder and the problem.
  explicit OutputFolder(const std::string& dir);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  // Throws OutputError when the folder cannot be made.
  void create();
  void keep() {
    keep_ = true;
    guard_.release();
  }
  // "DIR/" + name.
  std::string file(const std::string& name) const { return prefix_ + name; }
  // DIR, without a trailing '/'.
  const std::string& path() const { return dir_; }

 private:
  std::string dir_, prefix_;
  bool exists_ = false, created_ = false, keep_ = false;
  RemoveOnSignal guard_;  // a folder it made, removed (when empty) should a signal stop the run
};

// Into `set` when one is given (lands at its commit), else on its own.
void write_output(const std::string& path, const FileWriter& write, OutputSet* set);

}  // namespace hs
