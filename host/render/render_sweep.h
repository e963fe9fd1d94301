// The render command's work: pictures of one section or of a sweep (frames, contact sheet and,
// where ffmpeg is installed, MP4 and GIF).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "complex/complex.h"
#include "engine/engine.h"
#include "render/renderer.h"

namespace hs {

struct RenderJob {
  glm::dvec4 normal{0, 0, 0, 1};
  std::vector<double> offsets;  // one: a single picture; more: a sweep
  std::string output;           // OUT.png for one picture, a folder for a sweep
  bool to_folder = false;       // frames into `output` even for one offset
  int width = 960, height = 720;
  std::optional<CameraView> camera;  // unset: framed on the whole sweep
  Backend backend = Backend::Auto;
  bool colour_bar = true, wireframe = false;
  // Run the self-check once and draw each section's self-intersection curves (and say their
  // number and length in the caption).
  bool crossings = false;
  std::function<void(const std::string&)> progress;  // one line per picture; may be empty
};

// The contact sheet of a sweep: at most kSheetFrames frames, evenly spaced from the first to
// the last, four to a row, each shrunk (by 2 at least) so that the sheet is at most
// kSheetWidth pixels wide.
inline constexpr std::size_t kSheetFrames = 16;
inline constexpr int kSheetWidth = 2048;

// Where the job's pictures go: `output` a .png for one offset, else a folder (DIR/, or one that
// exists) of frames. Sets job.output and job.to_folder; throws ArgumentError for a single
// picture not named .png, or a sweep given a .png that is not a folder. job.offsets first.
void set_render_output(RenderJob& job, const std::string& output);

// Checks every output of the job without writing (the PNG's target, or the folder and the
// frames and sheet already in it; files/atomic_file.h's rules). Throws FileError.
void check_render_outputs(const RenderJob& job);

// Slices and renders every offset, keeping no frame in memory once written; writes
// frame_NNNN.png and sheet.png into a folder (made
// one level deep when missing; the frames and the sheet land together, or none of them), or
// the one PNG; then, where ffmpeg is installed, sweep.mp4 and sweep.gif. Throws FileError,
// std::invalid_argument and what the engine and the renderer throw.
void render_sections(const TetComplex& c, const RenderJob& job);

}  // namespace hs
