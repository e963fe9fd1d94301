#include "cli/graphics_options.h"

#include <stdexcept>
#include <vector>

#include "cli/options.h"
#include "files/error.h"

namespace hs::cli {

void parse_size(const std::string& text, int& w, int& h, int lo) {
  const auto x = text.find('x');
  std::size_t u1 = 0, u2 = 0;
  try {
    if (x == std::string::npos) throw ArgumentError("");
    w = std::stoi(text.substr(0, x), &u1);
    h = std::stoi(text.substr(x + 1), &u2);
  } catch (const std::exception&) {
    u1 = 0;
  }
  if (x == std::string::npos || u1 != x || u2 != text.size() - x - 1)
    throw ArgumentError("--size '" + text + "': expected WIDTHxHEIGHT");
  if (w < lo || h < lo || w > 8192 || h > 8192)
    throw ArgumentError("--size '" + text + "': width and height must be " + std::to_string(lo) + "..8192");
}

CameraView parse_camera(const std::string& text) {
  const std::vector<double> v = parse_number_list(text, "--camera");
  if (v.size() < 2 || v.size() > 3) throw ArgumentError("--camera '" + text + "': expected AZ,EL[,DIST]");
  CameraView view;
  view.azimuth = static_cast<float>(v[0]);
  view.elevation = static_cast<float>(v[1]);
  if (v.size() == 3) {
    if (!(v[2] > 0)) throw ArgumentError("--camera '" + text + "': the distance must be positive");
    view.distance = static_cast<float>(v[2]);
  }
  return view;
}

}  // namespace hs::cli
