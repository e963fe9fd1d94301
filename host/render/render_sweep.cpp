#include "render/render_sweep.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <cstdlib>
#include <iomanip>
#include <sstream>

#include "render/section_picture.h"
#include "topology/selfcheck.h"

namespace hs {

namespace {

bool have_ffmpeg() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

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
    if (job.progress) job.progress("self-check (double points of the complex)");
    check = run_selfcheck(*engine);
    if (job.progress)
      job.progress(check->embedded() ? "embedded: no self-intersection"
                                     : "immersed: " + std::to_string(check->pairs.size()) + " pairs");
  }
  Surface s;
  std::vector<Image> frames;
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
    if (sweep) frames.push_back(std::move(img));
  }
  if (sweep) write_png(contact_sheet(frames, std::min<int>(4, static_cast<int>(frames.size())), 2),
                      folder->file("sheet.png"), &outputs);
  outputs.commit();
  if (folder) folder->keep();
  if (!sweep) return;
  const std::string dir = folder->file("");
  if (job.progress) job.progress("contact sheet -> " + dir + "sheet.png");
  if (!have_ffmpeg()) {
    if (job.progress) job.progress("ffmpeg not installed: no MP4 or GIF (apt-get install ffmpeg)");
    return;
  }
  const std::string in = "'" + dir + "frame_%04d.png'";
  const int r1 = std::system(("ffmpeg -y -loglevel error -framerate 12 -i " + in +
                              " -pix_fmt yuv420p -vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' '" + dir + "sweep.mp4'")
                                 .c_str());
  const int r2 =
      std::system(("ffmpeg -y -loglevel error -framerate 12 -i " + in + " -vf 'scale=iw/2:-1' '" + dir + "sweep.gif'")
                      .c_str());
  if (job.progress) job.progress(std::string("video: ") + (r1 == 0 ? "sweep.mp4 " : "") + (r2 == 0 ? "sweep.gif" : ""));
}

}  // namespace hs
