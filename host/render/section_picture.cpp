#include "render/section_picture.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include <glm/common.hpp>

namespace hs {

std::string format_fixed(double x, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

Camera framed_camera(const TetComplex& c, Engine& engine, const glm::dvec4& n, const std::vector<double>& offsets) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  Surface s;
  for (double d : offsets) {
    engine.slice(Hyperplane::make(n, d), s);
    for (const auto& p : s.position) {
      lo = glm::min(lo, glm::vec3(p));
      hi = glm::max(hi, glm::vec3(p));
    }
  }
  Camera cam;
  if (lo.x <= hi.x) cam.frame(lo, hi);
  else cam.frame_projection(c, Hyperplane::make(n, offsets[0]));
  return cam;
}

std::vector<std::string> section_caption(const glm::dvec4& n, double offset, const Surface& s,
                                         const SurfaceTopology& top, std::int64_t tets, const std::string& title) {
  std::ostringstream l1, o;
  const bool w_axis = n.x == 0 && n.y == 0 && n.z == 0;
  l1 << title << (title.empty() ? "" : "   ");
  if (w_axis) l1 << "W0 = " << format_fixed(offset);
  else
    l1 << "N = (" << format_fixed(n.x) << "," << format_fixed(n.y) << "," << format_fixed(n.z) << "," << format_fixed(n.w)
       << ")   D = " << format_fixed(offset);
  o << s.active_tets.size() << " OF " << tets << " TETS CUT   " << s.num_triangles() << " TRIANGLES";
  if (s.num_triangles() > 0)
    o << "   EULER " << top.euler << "   " << top.components << (top.components == 1 ? " COMPONENT" : " COMPONENTS");
  else
    o << "   EMPTY: THE HYPERPLANE MISSES THE MANIFOLD";
  return {l1.str(), o.str()};
}

Image section_picture(Renderer& r, const Surface& s, const Camera& cam, const std::vector<std::string>& text, bool bar,
                      bool wire, bool folded, const Polylines* crossings) {
  Image img = r.render(s, cam, wire, crossings);
  const int scale = std::max(1, img.height / 360);
  for (std::size_t i = 0; i < text.size(); ++i)
    draw_text(img, 10 * scale, img.height - int(text.size() - i) * 11 * scale - 2 * scale, text[i], 0xFFE8E8E8u, scale);
  if (bar) draw_colour_bar(img, folded);
  return img;
}

}  // namespace hs
