// VTK's readers for .vtu and legacy .vtk unstructured grids, run in hyperslice-vtk
// (import/vtk_helper.cpp; import/helper_process.h says why a process).
#include "import/vtk_file.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <map>
#include <new>

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkCellTypes.h>
#include <vtkDataArray.h>
#include <vtkGenericCell.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkStringOutputWindow.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "files/atomic_file.h"
#include "files/machine.h"

namespace hs {

namespace {

// Collects the reader's first error instead of letting VTK print it; a string output window
// catches what other VTK objects print on the way.
struct ErrorLog {
  std::string first;
  static void on_error(vtkObject*, unsigned long, void* self, void* text) {
    auto* log = static_cast<ErrorLog*>(self);
    if (log->first.empty() && text) log->first = static_cast<const char*>(text);
  }
};

std::string one_line(std::string s) {
  // VTK's messages carry a file:line prefix and newlines; keep the last non-empty line.
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  const auto nl = s.find_last_of('\n');
  if (nl != std::string::npos) s = s.substr(nl + 1);
  // "vtkUnstructuredGridReader (0x55a4...): ...": the object's address says nothing to a user.
  const std::size_t at = s.find(" (0x");
  const std::size_t end = at == std::string::npos ? at : s.find(')', at);
  if (end != std::string::npos) s.erase(at, end - at + 1);
  return s.empty() ? "unreadable" : s;
}

// Everything VTK says while a file is read is caught here and kept off stderr: its output
// window (errors and warnings of every object, the reader's helpers included) and its logger
// (loguru, which prints to stderr by itself). A reader is trusted only when both stay silent:
// VTK reports a truncated file or a short array only as a warning, and its error code does
// not see the logger.
class QuietVtk {
 public:
  QuietVtk() : previous_(vtkOutputWindow::GetInstance()), stderr_verbosity_(vtkLogger::GetCurrentVerbosityCutoff()) {
    previous_->Register(nullptr);
    vtkOutputWindow::SetInstance(window_);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    vtkLogger::AddCallback("hyperslice-import", &QuietVtk::on_log, this, vtkLogger::VERBOSITY_WARNING);
  }
  ~QuietVtk() {
    vtkLogger::RemoveCallback("hyperslice-import");
    vtkLogger::SetStderrVerbosity(stderr_verbosity_);
    vtkOutputWindow::SetInstance(previous_);
    previous_->UnRegister(nullptr);
  }
  QuietVtk(const QuietVtk&) = delete;
  QuietVtk& operator=(const QuietVtk&) = delete;
  // What VTK said, the output window first; "" when nothing.
  std::string text() const {
    return window_->GetOutput() + logged_;
  }

 private:
  static void on_log(void* self, const vtkLogger::Message& m) {
    if (m.message) static_cast<QuietVtk*>(self)->logged_ += std::string(m.message) + "\n";
  }
  vtkOutputWindow* previous_;
  vtkLogger::Verbosity stderr_verbosity_;
  vtkNew<vtkStringOutputWindow> window_;
  std::string logged_;
};

// The size the file declares, read before VTK allocates it: NumberOfPoints and NumberOfCells
// of each <Piece> (XML), or the counts of the POINTS and CELLS lines (legacy; those of a
// binary file are found where they stand in its first 64 KiB). A compressed .vtu of a few
// hundred kilobytes can declare tens of millions of points.
struct Declared {
  double points = 0, cells = 0;
};

// The count on the first "CELLS n" line after `seen` (the text read so far), reading on from
// `f`; -1 when there is none.
double cells_line_count(std::ifstream& f, std::string seen) {
  const std::string key = "\nCELLS ";
  std::string chunk(1 << 20, '\0');
  std::string window = seen.size() > 64 ? seen.substr(seen.size() - 64) : seen;
  while (f) {
    f.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    window.append(chunk.data(), static_cast<std::size_t>(f.gcount()));
    const std::size_t at = window.find(key);
    if (at != std::string::npos) {
      // The number may straddle the chunk's end: read a little more.
      char more[64] = {};
      f.read(more, sizeof more - 1);
      window.append(more, static_cast<std::size_t>(f.gcount()));
      return std::strtod(window.c_str() + at + key.size(), nullptr);
    }
    window.erase(0, window.size() > 64 ? window.size() - 64 : 0);
  }
  return -1;
}

Declared declared_size(const std::string& path, bool xml) {
  std::ifstream f(path, std::ios::binary);
  std::string text(1 << 16, '\0');
  f.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(f.gcount()));
  auto number_after = [&](const std::string& key, std::size_t from) -> std::pair<double, std::size_t> {
    const std::size_t at = text.find(key, from);
    if (at == std::string::npos) return {0, std::string::npos};
    return {std::strtod(text.c_str() + at + key.size(), nullptr), at + key.size()};
  };
  Declared d;
  if (xml) {
    for (std::size_t at = 0;;) {
      const auto [p, next] = number_after("NumberOfPoints=\"", at);
      if (next == std::string::npos) break;
      const auto [c, after] = number_after("NumberOfCells=\"", next);
      d.points += p;
      d.cells += c;
      at = after == std::string::npos ? next : after;
    }
  } else {
    d.points = number_after("\nPOINTS ", 0).first;
    d.cells = number_after("\nCELLS ", 0).first;
    // The CELLS line follows the points' data, which may be megabytes: looked for in the
    // rest of the file, a chunk at a time (no more memory than the chunk).
    if (text.find("\nCELLS ") == std::string::npos) d.cells = cells_line_count(f, text);
  }
  return d;
}

// Refuses, before VTK reads it, a file that declares more than the machine can hold (each
// point costs VTK and the import a few copies of three doubles and its arrays, about 200
// bytes; each cell its connectivity, offset, type and the tetrahedron it becomes, about 120:
// loosely high, to refuse the absurd), or more points than its cells could use (27 each, a
// triquadratic hexahedron's, the most of VTK's fixed cells): unused points would only take
// memory.
void check_declared_size(const std::string& path, bool xml) {
  const Declared d = declared_size(path, xml);
  if (!std::isfinite(d.points) || !std::isfinite(d.cells) || d.points < 0)
    throw FileError(path, "the declared numbers of points and cells are not counts");
  if (d.cells >= 0 && d.points > 27 * d.cells + 1024)
    throw FileError(path, "declares " + std::to_string(std::llround(d.points)) + " points for " +
                              std::to_string(std::llround(d.cells)) + " cells: more than its cells can use");
  const double needed = d.points * 200 + d.cells * 120;
  const double available = static_cast<double>(available_memory_bytes());
  if (available > 0 && needed > available)
    throw FileError(path, "declares a mesh that needs about " + std::to_string(std::llround(needed / 1048576)) +
                              " MiB; this machine has " + std::to_string(std::llround(available / 1048576)) + " MiB available");
}

// The raw appended data of a .vtu: each block's header (a byte count, or for a compressed
// array the block count, sizes and compressed sizes) is read where the array's offset puts it
// and checked against the bytes the file has and the memory the machine has, before VTK
// allocates what the header says (a corrupt header once asked for 5e18 bytes).
void check_appended_blocks(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::string head(1 << 16, '\0');
  f.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(f.gcount()));
  const std::size_t appended = head.find("<AppendedData");
  if (appended == std::string::npos || head.find("encoding=\"raw\"", appended) == std::string::npos) return;
  const std::size_t underscore = head.find('_', head.find('>', appended));
  if (underscore == std::string::npos) return;  // VTK will say what is wrong
  f.clear();
  f.seekg(0, std::ios::end);
  const double file_size = static_cast<double>(f.tellg());
  const double start = static_cast<double>(underscore + 1);
  const bool wide = head.find("header_type=\"UInt64\"") != std::string::npos;
  const bool big_endian = head.find("byte_order=\"BigEndian\"") != std::string::npos;
  const bool compressed = head.find("compressor=\"") != std::string::npos;
  const std::size_t word = wide ? 8 : 4;
  auto header_word = [&](double at) -> double {
    if (at < 0 || at + static_cast<double>(word) > file_size) return -1;
    unsigned char b[8] = {};
    f.clear();
    f.seekg(static_cast<std::streamoff>(at));
    f.read(reinterpret_cast<char*>(b), static_cast<std::streamsize>(word));
    std::uint64_t v = 0;
    for (std::size_t k = 0; k < word; ++k) v |= std::uint64_t(b[big_endian ? word - 1 - k : k]) << (8 * k);
    return static_cast<double>(v);
  };
  const double available = static_cast<double>(available_memory_bytes());
  auto refuse = [&](const std::string& what) { throw FileError(path, "appended data: " + what); };
  for (std::size_t at = head.find("format=\"appended\""); at != std::string::npos && at < appended;
       at = head.find("format=\"appended\"", at + 1)) {
    const std::size_t element = head.rfind('<', at), close = head.find('>', at);
    const std::size_t off = head.find("offset=\"", element);
    if (off == std::string::npos || off > close) continue;
    const double block = start + std::strtod(head.c_str() + off + 8, nullptr);
    const double first = header_word(block);
    if (first < 0) refuse("an array's offset lies beyond the end of the file");
    if (!compressed) {
      if (block + static_cast<double>(word) + first > file_size)
        refuse("an array declares " + std::to_string(std::llround(first)) + " bytes, more than the file holds");
      continue;
    }
    // Compressed: nblocks, block size, last block size, then nblocks compressed sizes.
    const double blocks = first, size = header_word(block + static_cast<double>(word)),
                 last = header_word(block + 2.0 * static_cast<double>(word));
    if (size < 0 || last < 0 || blocks * static_cast<double>(word) > file_size)
      refuse("an array's block header does not fit in the file");
    const double raw = blocks * size;
    if (available > 0 && raw > available)
      refuse("an array inflates to " + std::to_string(std::llround(raw / 1048576)) + " MiB; this machine has " +
             std::to_string(std::llround(available / 1048576)) + " MiB available");
    double packed = 0;
    for (double k = 0; k < blocks; ++k) packed += std::max(0.0, header_word(block + (3 + k) * static_cast<double>(word)));
    if (block + (3 + blocks) * static_cast<double>(word) + packed > file_size)
      refuse("an array's compressed blocks declare more bytes than the file holds");
  }
}

// VTK's Update, with an allocation that fails (a size the file declares) reported as the
// file's problem, not as a bare std::bad_alloc.
void update(vtkAlgorithm* reader, const std::string& path) {
  try {
    reader->Update();
  } catch (const std::bad_alloc&) {
    throw FileError(path, "VTK could not allocate what the file declares (a size in it is beyond this machine's memory)");
  }
}

}  // namespace

void check_vtk_declarations(const std::string& path) {
  const bool xml = path.size() >= 4 && path.compare(path.size() - 4, 4, ".vtu") == 0;
  check_declared_size(path, xml);
  if (xml) check_appended_blocks(path);
}

TetMesh read_vtk_file(const std::string& path) {
  const bool xml = path.size() >= 4 && path.compare(path.size() - 4, 4, ".vtu") == 0;
  QuietVtk quiet;
  ErrorLog log;
  vtkNew<vtkCallbackCommand> on_error;
  on_error->SetCallback(&ErrorLog::on_error);
  on_error->SetClientData(&log);
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  TetMesh m;
  m.file = path;
  if (xml) {
    vtkNew<vtkXMLUnstructuredGridReader> r;
    if (!r->CanReadFile(path.c_str())) throw FileError(path, "not a VTK XML UnstructuredGrid file");
    check_vtk_declarations(path);
    r->AddObserver(vtkCommand::ErrorEvent, on_error);
    r->AddObserver(vtkCommand::WarningEvent, on_error);
    r->SetFileName(path.c_str());
    update(r, path);
    if (!log.first.empty() || !quiet.text().empty() || r->GetErrorCode() != 0 || !r->GetOutput())
      throw FileError(path, "VTK: " + one_line(log.first.empty() ? quiet.text() : log.first));
    grid = r->GetOutput();
    m.format = "VTK XML UnstructuredGrid";
  } else {
    vtkNew<vtkUnstructuredGridReader> r;
    r->AddObserver(vtkCommand::ErrorEvent, on_error);
    r->AddObserver(vtkCommand::WarningEvent, on_error);
    r->SetFileName(path.c_str());
    if (!r->IsFileUnstructuredGrid()) throw FileError(path, "not a VTK legacy UNSTRUCTURED_GRID file");
    check_vtk_declarations(path);
    update(r, path);
    if (!log.first.empty() || !quiet.text().empty() || r->GetErrorCode() != 0 || !r->GetOutput())
      throw FileError(path, "VTK: " + one_line(log.first.empty() ? quiet.text() : log.first));
    grid = r->GetOutput();
    m.format = "VTK legacy UNSTRUCTURED_GRID";
  }
  const vtkIdType P = grid->GetNumberOfPoints(), C = grid->GetNumberOfCells();
  m.points.resize(static_cast<std::size_t>(P));
  for (vtkIdType p = 0; p < P; ++p) grid->GetPoint(p, &m.points[static_cast<std::size_t>(p)].x);
  m.tets.reserve(static_cast<std::size_t>(4 * C));
  vtkCellArray* cells = grid->GetCells();
  std::map<int, int> dimension_of;  // cell type -> dimension, for the cells that are skipped
  for (vtkIdType k = 0; k < C; ++k) {
    const int type = grid->GetCellType(k);
    if (type == VTK_TETRA) {
      vtkIdType n = 0;
      const vtkIdType* ids = nullptr;
      cells->GetCellAtId(k, n, ids);
      if (n != 4) throw FileError(path, "cell " + std::to_string(k) + ": a tetrahedron with " + std::to_string(n) + " points");
      m.tets.insert(m.tets.end(), ids, ids + 4);
      m.cell_ids.push_back(k);
      continue;
    }
    const char* name = vtkCellTypes::GetClassNameFromTypeId(type);
    std::string label = name ? name : "type " + std::to_string(type);
    if (label.rfind("vtk", 0) == 0) label = label.substr(3);
    auto known = dimension_of.find(type);
    if (known == dimension_of.end()) {
      vtkNew<vtkGenericCell> probe;
      probe->SetCellType(type);
      known = dimension_of.emplace(type, probe->GetCellDimension()).first;
    }
    const int dim = known->second;
    (dim == 3 ? m.skipped_solids : m.ignored_lower_dim)[label] += 1;
  }
  vtkPointData* pd = grid->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i) {
    vtkDataArray* a = pd->GetArray(i);
    if (!a) continue;  // a string or other non-numeric array
    PointArray out;
    out.name = a->GetName() ? a->GetName() : "array" + std::to_string(i);
    out.components = a->GetNumberOfComponents();
    if (a->GetNumberOfTuples() != P)
      throw FileError(path, "point array '" + out.name + "': " + std::to_string(a->GetNumberOfTuples()) +
                                " tuples for " + std::to_string(P) + " points");
    out.values.resize(static_cast<std::size_t>(P) * out.components);
    for (vtkIdType p = 0; p < P; ++p)
      for (int k = 0; k < out.components; ++k) out.values[static_cast<std::size_t>(p) * out.components + k] = a->GetComponent(p, k);
    m.arrays.push_back(std::move(out));
  }
  return m;
}

}  // namespace hs
