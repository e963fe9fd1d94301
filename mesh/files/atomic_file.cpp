#include "files/atomic_file.h"

#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <streambuf>

namespace hs {

namespace {

enum class Kind { Replace, Stream };

struct Target {
  Kind kind = Kind::Replace;
  std::string path;    // where the bytes go: the requested path with symbolic links followed
  std::string folder;  // its folder (for the temporary)
  bool exists = false;
  struct stat st {};
};

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string base_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string why(int err) { return std::strerror(err); }

// Follows symbolic links (a dangling one names the file it will create), then applies the
// rules of atomic_file.h.
Target resolve(const std::string& requested) {
  if (requested.empty()) throw OutputError("(empty)", "no output path given");
  Target t;
  t.path = requested;
  // A pipe or a terminal, however named (/dev/stdout is a link to /proc/self/fd/1, and that
  // one to "pipe:[N]", which names no file): written through the name as given.
  struct stat end {};
  if (::stat(requested.c_str(), &end) == 0 && (S_ISFIFO(end.st_mode) || S_ISCHR(end.st_mode))) {
    t.kind = Kind::Stream;
    t.exists = true;
    t.st = end;
    return t;
  }
  for (int hops = 0;; ++hops) {
    struct stat lst {};
    if (::lstat(t.path.c_str(), &lst) != 0) {
      if (errno != ENOENT) throw OutputError(requested, "cannot inspect: " + why(errno));
      break;  // absent: a new file
    }
    if (!S_ISLNK(lst.st_mode)) break;
    if (hops >= 32) throw OutputError(requested, "too many levels of symbolic links");
    // The kernel's protected_symlinks rule, which following links by readlink would bypass:
    // in a sticky world-writable folder (/tmp), a link is followed only when its owner is
    // the user or the folder's owner.
    struct stat fst {};
    const std::string link_folder = folder_of(t.path);
    if (::stat(link_folder.c_str(), &fst) == 0 && (fst.st_mode & S_ISVTX) && (fst.st_mode & S_IWOTH) &&
        lst.st_uid != ::geteuid() && lst.st_uid != fst.st_uid)
      throw OutputError(requested, "is a symbolic link of another user in the sticky world-writable folder " + link_folder +
                                     ": not followed (the kernel's protected_symlinks rule)");
    char buf[PATH_MAX];
    const ssize_t n = ::readlink(t.path.c_str(), buf, sizeof buf - 1);
    if (n < 0) throw OutputError(requested, "cannot read the symbolic link: " + why(errno));
    buf[n] = 0;
    const std::string link(buf);
    t.path = link[0] == '/' ? link : folder_of(t.path) + "/" + link;
  }
  t.folder = folder_of(t.path);
  const std::string name = base_of(t.path);
  if (name.empty() || name == "." || name == "..") throw OutputError(requested, "not a file name");
  if (name.size() > NAME_MAX) throw OutputError(requested, "the file name is longer than " + std::to_string(NAME_MAX) + " bytes");
  struct stat dst {};
  if (::stat(t.folder.c_str(), &dst) != 0) throw OutputError(requested, "the folder " + t.folder + " does not exist");
  if (!S_ISDIR(dst.st_mode)) throw OutputError(requested, t.folder + " is not a folder");
  t.exists = ::stat(t.path.c_str(), &t.st) == 0;
  if (t.exists) {
    const mode_t m = t.st.st_mode;
    if (S_ISCHR(m) || S_ISFIFO(m)) {
      t.kind = Kind::Stream;
      return t;
    }
    if (S_ISDIR(m)) throw OutputError(requested, "is a directory");
    if (!S_ISREG(m)) throw OutputError(requested, "is not a regular file (a block device or a socket): not replaced");
    if ((m & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0 || ::access(t.path.c_str(), W_OK) != 0)
      throw OutputError(requested, "is read-only: not replaced");
  }
  if (::access(t.folder.c_str(), W_OK) != 0) throw OutputError(requested, "the folder " + t.folder + " is not writable: " + why(errno));
  return t;
}

// What makes two targets the same file: the device and inode of an existing one, else the
// real path of its folder and its name.
std::string identity(const Target& t) {
  if (t.exists) return "inode " + std::to_string(t.st.st_dev) + ":" + std::to_string(t.st.st_ino);
  char real[PATH_MAX];
  const std::string folder = ::realpath(t.folder.c_str(), real) ? std::string(real) : t.folder;
  return "path " + folder + "/" + base_of(t.path);
}

// A file descriptor as an output stream (a FIFO opened without blocking).
class FdBuffer : public std::streambuf {
 public:
  explicit FdBuffer(int fd) : fd_(fd) { setp(buf_, buf_ + sizeof buf_); }
  ~FdBuffer() override { ::close(fd_); }
  FdBuffer(const FdBuffer&) = delete;
  FdBuffer& operator=(const FdBuffer&) = delete;

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (c != traits_type::eof()) {
      *pptr() = static_cast<char>(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    const char* at = pbase();
    while (at < pptr()) {
      const ssize_t n = ::write(fd_, at, static_cast<std::size_t>(pptr() - at));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      at += n;
    }
    setp(buf_, buf_ + sizeof buf_);
    return true;
  }
  int fd_;
  char buf_[1 << 16];
};

// Runs the writer into an open stream and reports the first failure, naming `shown`.
void run_writer(std::ostream& f, const FileWriter& write, const std::string& shown) {
  errno = 0;
  write(f);
  f.flush();
  if (!f) throw OutputError(shown, "write failed: " + (errno ? why(errno) : std::string("stream error")));
}

void run_writer(std::ofstream& f, const FileWriter& write, const std::string& shown) {
  run_writer(static_cast<std::ostream&>(f), write, shown);
  f.close();
  if (!f) throw OutputError(shown, "write failed on close: " + (errno ? why(errno) : std::string("stream error")));
}

mode_t default_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

// Writes a temporary beside the target with the target's permissions; returns its name.
std::string write_temporary(const Target& t, const FileWriter& write, const std::string& shown, RemoveOnSignal& guard) {
  std::string name = t.folder + "/.hs-XXXXXX";
  int fd = -1;
  {
    const SignalsHeld held;  // made and registered, or neither, when a signal comes
    fd = ::mkstemp(name.data());
    if (fd >= 0) guard = RemoveOnSignal(name, false);
  }
  if (fd < 0) throw OutputError(shown, "cannot create a temporary file in " + t.folder + ": " + why(errno));
  const mode_t mode = t.exists ? (t.st.st_mode & 07777) : default_mode();
  bool ok = ::fchmod(fd, mode) == 0;
  if (t.exists && ::geteuid() == 0 && ::fchown(fd, t.st.st_uid, t.st.st_gid) != 0) ok = false;
  const int err = errno;
  ::close(fd);
  try {
    if (!ok) throw OutputError(shown, "cannot set the permissions of the temporary file: " + why(err));
    std::ofstream f(name, std::ios::binary | std::ios::trunc);
    if (!f) throw OutputError(shown, "cannot open the temporary file for writing: " + why(errno));
    run_writer(f, write, shown);
  } catch (...) {
    std::remove(name.c_str());
    throw;
  }
  return name;
}

// A FIFO is opened without blocking, waited for up to kFifoReaderWait_s until a reader comes,
// then written with blocking writes; a character device is opened as it is.
constexpr double kFifoReaderWait_s = 10;

void write_through(const Target& t, const FileWriter& write, const std::string& shown) {
  if (!S_ISFIFO(t.st.st_mode)) {
    std::ofstream f(t.path, std::ios::binary);
    if (!f) throw OutputError(shown, "cannot open for writing: " + why(errno));
    return run_writer(f, write, shown);
  }
  int fd = -1;
  for (int waited_ms = 0;; waited_ms += 50) {
    fd = ::open(t.path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd >= 0) break;
    if (errno != ENXIO) throw OutputError(shown, "cannot open for writing: " + why(errno));
    if (waited_ms >= kFifoReaderWait_s * 1000)
      throw OutputError(shown, "is a FIFO that nobody reads (waited " + std::to_string(static_cast<int>(kFifoReaderWait_s)) + " s)");
    ::usleep(50'000);
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  FdBuffer buffer(fd);
  std::ostream f(&buffer);
  run_writer(f, write, shown);
}

}  // namespace

void check_output_path(const std::string& path) { resolve(path); }

void write_file_atomically(const std::string& path, const FileWriter& write) {
  OutputSet set;
  set.add(path, write);
  set.commit();
}

OutputSet::~OutputSet() {
  for (const Staged& s : staged_)
    if (!s.temporary.empty()) std::remove(s.temporary.c_str());
}

void OutputSet::add(const std::string& path, const FileWriter& write) {
  const Target t = resolve(path);
  const std::string id = identity(t);
  for (const Staged& s : staged_)
    if (s.identity == id) throw OutputError(path, "is the same file as the output " + s.shown + ": name two different files");
  if (t.kind == Kind::Stream) {
    // Kept, so that a second output into the same pipe is refused too.
    staged_.push_back({"", t.path, path, id, {}});
    return write_through(t, write, path);
  }
  Staged s{"", t.path, path, id, {}};
  s.temporary = write_temporary(t, write, path, s.guard);
  staged_.push_back(std::move(s));
}

bool same_file(const std::string& a, const std::string& b) { return identity(resolve(a)) == identity(resolve(b)); }

void write_output(const std::string& path, const FileWriter& write, OutputSet* set) {
  if (set) set->add(path, write);
  else write_file_atomically(path, write);
}

void OutputSet::commit() {
  while (!staged_.empty()) {
    const Staged& s = staged_.front();
    if (!s.temporary.empty() && std::rename(s.temporary.c_str(), s.target.c_str()) != 0)
      throw OutputError(s.shown, "cannot rename the temporary file into place: " + why(errno));
    staged_.erase(staged_.begin());
  }
}

OutputFolder::OutputFolder(const std::string& dir)
    : dir_(dir.size() > 1 && dir.back() == '/' ? dir.substr(0, dir.size() - 1) : dir), prefix_(dir_ + "/") {
  if (dir_.empty()) throw OutputError("(empty)", "no output folder given");
  struct stat st {};
  if (::stat(dir_.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) throw OutputError(dir, "exists and is not a folder");
    if (::access(dir_.c_str(), W_OK) != 0) throw OutputError(dir, "the output folder is not writable");
    exists_ = true;
    return;
  }
  const std::string parent = std::filesystem::path(dir_).parent_path().string();
  const std::string p = parent.empty() ? "." : parent;
  if (::stat(p.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw OutputError(dir, "the folder " + p + " does not exist (output folders are made one level deep)");
  if (::access(p.c_str(), W_OK) != 0) throw OutputError(dir, "cannot make the output folder: " + p + " is not writable");
}

OutputFolder::~OutputFolder() {
  if (created_ && !keep_) ::rmdir(dir_.c_str());  // only if empty: never removes anyone's files
}

void OutputFolder::create() {
  if (exists_) return;
  {
    const SignalsHeld held;
    if (::mkdir(dir_.c_str(), 0777) != 0 && errno != EEXIST)
      throw OutputError(dir_, std::string("cannot make the output folder: ") + std::strerror(errno));
    guard_ = RemoveOnSignal(dir_, true);
  }
  exists_ = created_ = true;
}

}  // namespace hs
