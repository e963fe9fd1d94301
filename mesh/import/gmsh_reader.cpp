// Gmsh's .msh, versions 2 and 4, ASCII and binary, read by Gmsh's SDK in hyperslice-gmsh
// (import/gmsh_helper.cpp: the process and its reasons; import/mesh_answer.h: its answer).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <tuple>

#include "files/atomic_file.h"
#include "files/machine.h"
#include "import/helper_process.h"
#include "import/mesh_answer.h"
#include "import/tet_mesh.h"

namespace hs {

bool built_with_gmsh() {
#ifdef HS_WITH_GMSH
  return true;
#else
  return false;
#endif
}

std::string msh_header_problem(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return "cannot open for reading";
  char head[64] = {};
  f.read(head, sizeof head);
  const std::string text(head, static_cast<std::size_t>(f.gcount()));
  // Gmsh parses a .msh that is not MSH as a .geo script, whose SystemCall runs a shell
  // command: only a file that starts as MSH does (after blank space) reaches Gmsh.
  std::size_t at = 0;
  while (at < text.size() && (text[at] == ' ' || text[at] == '\t' || text[at] == '\r' || text[at] == '\n')) ++at;
  for (const std::string tag : {"$MeshFormat", "$NOD"}) {
    const std::size_t end = at + tag.size();
    if (text.compare(at, tag.size(), tag) == 0 && end < text.size() && (text[end] == '\n' || text[end] == '\r'))
      return "";
  }
  return "not an MSH file: it must begin with $MeshFormat (or the legacy $NOD); only MSH meshes are read, never Gmsh "
         "scripts (.geo)";
}

namespace {

// The offset just after the first line at or after `from` that is exactly `key` (at `from`
// itself or after a newline), searched a chunk at a time; -1 when there is none. The sections
// come in order, so each search starts where the one before ended: the file is read once.
std::int64_t offset_after_line(std::ifstream& f, const std::string& key, std::int64_t from = 0) {
  f.clear();
  f.seekg(from);
  const std::string needle = "\n" + key;
  std::string window = "\n", chunk(1 << 20, '\0');
  std::int64_t window_start = from - 1;  // the file offset of window[0] (a virtual newline before `from`)
  while (f) {
    f.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    window.append(chunk.data(), static_cast<std::size_t>(f.gcount()));
    for (std::size_t at = window.find(needle); at != std::string::npos; at = window.find(needle, at + 1)) {
      const std::size_t end = at + needle.size();
      if (end < window.size() && (window[end] == '\n' || window[end] == '\r')) {
        const std::size_t next = window[end] == '\r' && end + 1 < window.size() && window[end + 1] == '\n' ? end + 2 : end + 1;
        return window_start + static_cast<std::int64_t>(next);
      }
    }
    const std::size_t keep = std::min(window.size(), needle.size() + 1);
    window_start += static_cast<std::int64_t>(window.size() - keep);
    window.erase(0, window.size() - keep);
  }
  return -1;
}

// The first count of the section that starts at `at`: an ASCII number, or in MSH 4 binary
// the second size_t of the section's header (numEntityBlocks, then the count).
double section_count(std::ifstream& f, std::int64_t at, bool msh4, bool binary, int data_size) {
  f.clear();
  f.seekg(at);
  if (msh4 && binary) {
    std::uint64_t words[2] = {0, 0};
    if (data_size != 8) return -1;
    f.read(reinterpret_cast<char*>(words), sizeof words);
    return f.gcount() == sizeof words ? static_cast<double>(words[1]) : -1;
  }
  double first = -1, second = -1;
  f >> first;
  if (!msh4) return f ? first : -1;
  f >> second;
  return f ? second : -1;
}

}  // namespace

std::string msh_size_problem(const std::string& path) {
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  if (!f) return "cannot open for reading";
  const double size = static_cast<double>(f.tellg());
  // "$MeshFormat\n4.1 0 8": version, file type (1: binary), data size.
  double version = 1;
  int binary = 0, data_size = 8;
  const std::int64_t format = offset_after_line(f, "$MeshFormat");
  if (format >= 0) {
    f.clear();
    f.seekg(format);
    f >> version >> binary >> data_size;
    if (!f) return "the $MeshFormat line is not \"VERSION FILE-TYPE DATA-SIZE\"";
  }
  const bool msh4 = version >= 4;
  // The least bytes a node and an element take: "1 0 0 0\n" and "1 4 2 1 2 3 4"-like lines in
  // ASCII, a tag and three doubles, a tag, in binary.
  const double node_bytes = binary ? 32 : 8, element_bytes = binary ? 8 : 4;
  double nodes = 0, elements = 0;
  std::int64_t from = std::max<std::int64_t>(format, 0);
  for (const auto& [key, bytes, count] : {std::tuple<const char*, double, double*>{msh4 || format >= 0 ? "$Nodes" : "$NOD", node_bytes, &nodes},
                                          {msh4 || format >= 0 ? "$Elements" : "$ELM", element_bytes, &elements}}) {
    const std::int64_t at = offset_after_line(f, key, from);
    if (at < 0) continue;
    from = at;
    const double n = section_count(f, at, msh4, binary != 0, data_size);
    if (!(n >= 0)) return std::string(key) + ": the count is not a number";
    if (n * bytes > size)
      return std::string(key) + " declares " + std::to_string(std::llround(n)) + " entries, more than the file's " +
             std::to_string(std::llround(size)) + " bytes can hold";
    *count = n;
  }
  // Gmsh keeps a node in about 200 bytes and an element in about 150 (loosely high).
  const double needed = nodes * 200 + elements * 150, available = static_cast<double>(available_memory_bytes());
  if (available > 0 && needed > available / 2)
    return "declares a mesh that needs about " + std::to_string(std::llround(needed / 1048576)) +
           " MiB in Gmsh; this machine has " + std::to_string(std::llround(available / 1048576)) + " MiB available";
  return "";
}

TetMesh read_gmsh_mesh(const std::string& path) {
  if (!built_with_gmsh())
    throw FileError(path, "this hyperslice was built without Gmsh: rebuild with -DHS_WITH_GMSH=ON (Debian libgmsh-dev) to read .msh");
  const std::string header = msh_header_problem(path);
  if (!header.empty()) throw FileError(path, header);
  const std::string sizes = msh_size_problem(path);
  if (!sizes.empty()) throw FileError(path, sizes);
  try {
    detail::ScratchFolder scratch;
    const std::string answer_path = scratch.file("mesh.bin");
    detail::run_helper("hyperslice-gmsh", {"read", path, answer_path}, scratch, "Gmsh");
    return detail::read_mesh_answer(answer_path, path);
  } catch (const std::runtime_error& e) {
    throw FileError(path, e.what());
  }
}

}  // namespace hs
