#include "render/render_sweep.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "files/child_process.h"
#include "files/error.h"
#include "render/section_picture.h"
#include "topology/selfcheck.h"

namespace hs {

namespace {

// ffmpeg makes one video of the frames: run in the frames' folder, so that the folder's name
// (any bytes at all) is never part of an argument; written under a hidden name and renamed.
bool make_video(const std::string& ffmpeg, const std::string& dir, const std::string& name,
                const std::string& filter) {
  const std::string staged = ".hs-" + name;
  ChildSpec spec;
  spec.program = ffmpeg;
  spec.cwd = dir;
  spec.args = {"-nostdin", "-y", "-loglevel", "error", "-framerate", "12", "-i", "frame_%04d.png"};
  if (name.size() > 4 && name.compare(name.size() - 4, 4, ".mp4") == 0) spec.args.insert(spec.args.end(), {"-pix_fmt", "yuv420p"});
  spec.args.insert(spec.args.end(), {"-vf", filter, staged});
  spec.timeout_s = 600;
  const bool ok = run_child(spec).ok();
  std::error_code ec;
  if (ok) std::filesystem::rename(dir + "/" + staged, dir + "/" + name, ec);
  if (!ok || ec) std::filesystem::remove(dir + "/" + staged, ec);
  return ok && !ec;
}

std::vector<std::string> frame_names(std::size_t count) {
  std::vector<std::string> names;
  for (std::size_t k = 0; k < count; ++k) {
    std::ostringstream name;
    name << "frame_" << std::setw(4) << std::setfill('0') << k << ".png";
    names.push_back(name.str());
  }
  return names;
}

}  // namespace

void set_render_output(RenderJob& job, const std::string& output) {
  if (output.empty()) throw ArgumentError("render: -o OUT.png or -o DIR/ is required");
  job.output = output;
  const bool png = output.size() >= 4 && output.substr(output.size() - 4) == ".png";
  const bool folder = std::filesystem::is_directory(output);
  job.to_folder = job.offsets.size() > 1 || output.back() == '/' || folder;
  if (!job.to_folder && !png)
    throw ArgumentError("-o " + output + ": a single picture must end in .png (or give a folder, DIR/)");
  if (job.offsets.size() > 1 && png && !folder)
    throw ArgumentError("-o " + output + ": a sweep writes a folder of frames; give a folder (DIR/)");
}

void check_render_outputs(const RenderJob& job) {
  if (job.offsets.empty()) throw std::invalid_argument("render: no offset given");
  if (!(job.to_folder || job.offsets.size() > 1)) return check_output_path(job.output);
  OutputFolder folder(job.output);
  if (!std::filesystem::is_directory(job.output)) return;  // a new folder: nothing in it to check
  for (const std::string& name : frame_names(job.offsets.size())) check_output_path(folder.file(name));
  if (job.offsets.size() > 1) check_output_path(folder.file("sheet.png"));
}

void render_sections(const TetComplex& c, const RenderJob& job) {
  check_render_outputs(job);
  const bool sweep = job.offsets.size() > 1, to_folder = job.to_folder || sweep;
  std::optional<OutputFolder> folder;
  if (to_folder) folder.emplace(job.output);
  const std::vector<std::string> names = frame_names(job.offsets.size());
  auto engine = make_engine(c, {job.backend});
  Renderer renderer(job.width, job.height);
  Camera cam = framed_camera(c, *engine, job.normal, job.offsets);
  if (job.camera) cam.set_view(*job.camera);
  std::optional<SelfCheck> check;
  if (job.crossings) {
    check_selfcheck_input(c);
    if (job.progress) job.progress("self-check (double points of the complex)");
    check = run_selfcheck(*engine);
    if (job.progress)
      job.progress(check->embedded() ? "embedded: no self-intersection"
                                     : "immersed: " + std::to_string(check->pairs.size()) + " pairs");
  }
  Surface s;
  // The contact sheet is made as the frames come, from thumbnails of at most kSheetFrames of
  // them, evenly spaced: a sweep's memory does not grow with its frames (each frame is on disk,
  // staged, as soon as it is drawn), and the sheet stays a picture one can open.
  const std::size_t N = job.offsets.size(), shown = std::min(N, kSheetFrames);
  const int columns = static_cast<int>(std::min<std::size_t>(4, shown));
  const int shrink = std::max(2, (columns * job.width + kSheetWidth - 1) / kSheetWidth);
  auto on_sheet = [&](std::size_t k) {
    if (shown <= 1) return k == 0;
    for (std::size_t j = 0; j < shown; ++j)
      if (j * (N - 1) / (shown - 1) == k) return true;
    return false;
  };
  std::vector<Image> thumbnails;
  OutputSet outputs;  // the frames and the sheet land together, or none of them
  if (folder) folder->create();
  for (std::size_t k = 0; k < job.offsets.size(); ++k) {
    const Hyperplane h = Hyperplane::make(job.normal, job.offsets[k]);
    engine->slice(h, s);
    const SurfaceTopology top = analyze(s);
    std::vector<std::string> caption = section_caption(job.normal, job.offsets[k], s, top, c.num_tets());
    if (engine->folded_hue()) caption.insert(caption.begin(), kFoldedCaption);
    CrossingCurves crossing;
    if (check) {
      crossing = section_crossings(check->surface, h);
      const std::size_t near = find_near_misses(s, kNearMissFactor, &crossing).size();
      caption.insert(caption.begin(), (check->embedded() ? std::string("EMBEDDED: NO SELF-INTERSECTION")
                                                         : "SELF-INTERSECTION (WHITE): " + std::to_string(crossing.curves) +
                                                               " CURVES, LENGTH " + format_fixed(crossing.length)) +
                                          "   " + std::to_string(near) + " NEAR MISSES");
    }
    Image img = section_picture(renderer, s, cam, caption, job.colour_bar, job.wireframe, engine->folded_hue(),
                                check ? &crossing.lines : nullptr);
    const std::string path = folder ? folder->file(names[k]) : job.output;
    write_png(img, path, &outputs);
    if (job.progress)
      job.progress(std::to_string(k + 1) + "/" + std::to_string(job.offsets.size()) + " offset " +
                   std::to_string(job.offsets[k]) + " -> " + path);
    if (sweep && on_sheet(k)) thumbnails.push_back(contact_sheet({img}, 1, shrink));
  }
  if (sweep) write_png(contact_sheet(thumbnails, columns, 1), folder->file("sheet.png"), &outputs);
  outputs.commit();
  if (folder) folder->keep();
  if (!sweep) return;
  const std::string dir = folder->file("");
  if (job.progress) job.progress("contact sheet -> " + dir + "sheet.png");
  const std::string ffmpeg = find_program("ffmpeg");
  if (ffmpeg.empty()) {
    if (job.progress) job.progress("ffmpeg not installed: no MP4 or GIF (apt-get install ffmpeg)");
    return;
  }
  const bool r1 = make_video(ffmpeg, folder->path(), "sweep.mp4", "scale=trunc(iw/2)*2:trunc(ih/2)*2");
  const bool r2 = make_video(ffmpeg, folder->path(), "sweep.gif", "scale=iw/2:-1");
  if (job.progress) job.progress(std::string("video: ") + (r1 ? "sweep.mp4 " : "") + (r2 ? "sweep.gif" : ""));
}

}  // namespace hs
