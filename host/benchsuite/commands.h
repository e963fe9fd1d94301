// The user's figures: whole commands, each in a fresh process as a user runs it, timed from
// fork to exit with its peak memory (VmHWM, which the child reports at exit), beside the same job done the way a
// ParaView user would with VTK on the same mesh (read the .vtu export, contour on n.R4 - d with
// merged points and normals, write a zlib-compressed .vtp).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "benchsuite/spec.h"

namespace hs::bench {

struct CommandFigure {
  std::string name;                  // "slice -o out.vtp", "info", ..., "vtk read+contour+write"
  std::vector<std::string> args;     // the command line after the program
  std::int64_t sites = 0, tets = 0;
  double file_mib = 0;               // the complex file's size (the .vtu's for the VTK job)
  std::vector<double> wall_s;        // every run, in the order run
  double median_s = 0, peak_mib = 0; // median wall time; the largest peak memory of the runs
};
nlohmann::ordered_json to_json(const CommandFigure& f);

struct CommandOptions {
  std::string executable;  // the hyperslice binary
  std::string file;        // the complex file (version 2), validated or not
  std::string vtu;         // its .vtu export, for the VTK job ("" without VTK)
  std::string scratch;     // a folder for the outputs
  std::int64_t sites = 0, tets = 0;
  int runs = 3;            // each command's runs, the commands alternating round by round
  bool view = false;       // also `view --frames 1` (needs a display)
  std::function<void(const std::string&)> progress;
};

// Runs the commands: `slice FILE --offset 2.9 -o out.vtp`, `info`, `validate`, `validate
// --revalidate` (the first validation of a file), `timeline --json`, with `view` `view
// --frames 1` (to its first frame), and with VTK the VTK job (`bench --vtk-job`, in a process
// of its own like the others). The file is validated once before, as a user's second command
// finds it. Throws std::runtime_error when a command fails.
std::vector<CommandFigure> run_command_figures(const CommandOptions& o);

// The VTK job itself, run by `hyperslice bench --vtk-job IN.vtu --vtk-offset D -o OUT.vtp`:
// vtkXMLUnstructuredGridReader, the scalar R4 . (0,0,0,1) - d, vtkContour3DLinearGrid (merged
// points, normals), vtkXMLPolyDataWriter (appended, zlib). Returns the triangle count. Throws
// std::runtime_error without VTK or on a file VTK cannot read.
std::int64_t run_vtk_user_job(const std::string& vtu, double offset, const std::string& vtp);

}  // namespace hs::bench
