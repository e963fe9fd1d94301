#include "plot/timeline_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <ostream>
#include <stdexcept>

#include <cairo-svg.h>
#include <cairo.h>

#include "files/atomic_file.h"

namespace hs {

namespace {

constexpr double kWidth = 1200, kHeight = 560;
constexpr double kLeft = 70, kRight = 20, kTop = 50, kGap = 40, kBottom = 60;

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

cairo_status_t to_stream(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::ostream*>(closure);
  out->write(reinterpret_cast<const char*>(data), length);
  return out->good() ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

// Colours of the indices 0..3 (degenerate: grey), as in the viewer's timeline.
void index_colour(cairo_t* cr, int index) {
  static const double rgb[5][3] = {{0.16, 0.38, 0.85}, {0.15, 0.62, 0.25}, {0.90, 0.50, 0.05}, {0.80, 0.10, 0.15},
                                   {0.45, 0.45, 0.45}};
  const int k = index >= 0 && index <= 3 ? index : 4;
  cairo_set_source_rgb(cr, rgb[k][0], rgb[k][1], rgb[k][2]);
}

std::string short_number(double x) {
  if (std::fabs(x) < 1e-9) x = 0.0;  // no "-0"
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", x);
  return b;
}

class Painter {
 public:
  Painter(cairo_t* cr, const Timeline& tl, const TimelinePlotLabels& labels) : cr_(cr), tl_(tl), labels_(labels) {
    lo_ = tl.critical.front().offset;
    hi_ = tl.critical.back().offset;
    const double pad = 0.04 * std::max(hi_ - lo_, 1e-6);
    lo_ -= pad;
    hi_ += pad;
    panel_ = (kHeight - kTop - kGap - kBottom) / 2;
  }

  void draw() {
    cairo_set_source_rgb(cr_, 1, 1, 1);
    cairo_paint(cr_);
    cairo_select_font_face(cr_, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    bands();
    std::int64_t euler_lo = 0, euler_hi = 0, parts_hi = 1;
    for (const auto& in : tl_.intervals) {
      euler_lo = std::min(euler_lo, in.shape.euler);
      euler_hi = std::max(euler_hi, in.shape.euler);
      parts_hi = std::max<std::int64_t>(parts_hi, static_cast<std::int64_t>(in.shape.components.size()));
    }
    panel(kTop, "Euler characteristic", double(euler_lo), double(euler_hi),
          [](const TimelineInterval& in) { return double(in.shape.euler); });
    panel(kTop + panel_ + kGap, "components", 0.0, double(parts_hi),
          [](const TimelineInterval& in) { return double(in.shape.components.size()); });
    critical_marks();
    cairo_set_source_rgb(cr_, 0, 0, 0);
    cairo_set_font_size(cr_, 15);
    cairo_move_to(cr_, kLeft, 28);
    cairo_show_text(cr_, labels_.title.c_str());
    cairo_set_font_size(cr_, 12);
    const std::string axis = labels_.quantity;
    cairo_text_extents_t ext;
    cairo_text_extents(cr_, axis.c_str(), &ext);
    cairo_move_to(cr_, kLeft + (kWidth - kLeft - kRight - ext.width) / 2, kHeight - 12);
    cairo_show_text(cr_, axis.c_str());
  }

 private:
  double x(double offset) const { return kLeft + (offset - lo_) / (hi_ - lo_) * (kWidth - kLeft - kRight); }
  double clamp_x(double offset) const {
    if (std::isinf(offset)) return offset < 0 ? kLeft : kWidth - kRight;
    return std::clamp(x(offset), kLeft, kWidth - kRight);
  }

  // The merged intervals as alternating bands, each named where it is wide enough.
  void bands() {
    const double top = kTop, bottom = kTop + 2 * panel_ + kGap;
    for (std::size_t k = 0; k < tl_.merged.size(); ++k) {
      const MergedInterval& m = tl_.merged[k];
      const double x0 = clamp_x(m.lo), x1 = clamp_x(m.hi);
      if (k % 2) cairo_set_source_rgb(cr_, 0.93, 0.95, 0.98);
      else cairo_set_source_rgb(cr_, 0.98, 0.98, 0.98);
      cairo_rectangle(cr_, x0, top, x1 - x0, bottom - top);
      cairo_fill(cr_);
      const std::string name = m.shape.describe();
      if (name == "empty") continue;
      cairo_set_font_size(cr_, 11);
      cairo_text_extents_t ext;
      cairo_text_extents(cr_, name.c_str(), &ext);
      cairo_set_source_rgb(cr_, 0.25, 0.25, 0.35);
      if (ext.width + 8 < x1 - x0) {
        cairo_move_to(cr_, (x0 + x1 - ext.width) / 2, top + 14);
        cairo_show_text(cr_, name.c_str());
      } else if (x1 - x0 > 12) {  // narrow: written upwards
        cairo_save(cr_);
        cairo_move_to(cr_, (x0 + x1) / 2 + 4, top + 8 + ext.width);
        cairo_rotate(cr_, -M_PI / 2);
        cairo_show_text(cr_, name.c_str());
        cairo_restore(cr_);
      }
    }
  }

  template <class Value>
  void panel(double top, const char* name, double vlo, double vhi, Value value) {
    const double margin = 0.12 * std::max(1.0, vhi - vlo);
    vlo -= margin;
    vhi += margin;
    const auto y = [&](double v) { return top + panel_ - (v - vlo) / (vhi - vlo) * panel_; };
    // Frame, zero line and integer ticks.
    cairo_set_line_width(cr_, 1);
    cairo_set_source_rgb(cr_, 0.3, 0.3, 0.3);
    cairo_rectangle(cr_, kLeft, top, kWidth - kLeft - kRight, panel_);
    cairo_stroke(cr_);
    const double step = std::max(1.0, std::ceil((vhi - vlo) / 6.0));
    cairo_set_font_size(cr_, 11);
    for (double v = std::ceil(vlo / step) * step; v <= vhi; v += step) {
      cairo_set_source_rgb(cr_, 0.85, 0.85, 0.85);
      cairo_move_to(cr_, kLeft, y(v));
      cairo_line_to(cr_, kWidth - kRight, y(v));
      cairo_stroke(cr_);
      cairo_set_source_rgb(cr_, 0.2, 0.2, 0.2);
      const std::string label = short_number(v);
      cairo_text_extents_t ext;
      cairo_text_extents(cr_, label.c_str(), &ext);
      cairo_move_to(cr_, kLeft - 6 - ext.width, y(v) + 4);
      cairo_show_text(cr_, label.c_str());
    }
    cairo_save(cr_);
    cairo_move_to(cr_, 16, top + panel_ / 2 + 50);
    cairo_rotate(cr_, -M_PI / 2);
    cairo_show_text(cr_, name);
    cairo_restore(cr_);
    // The step function over every interval.
    cairo_set_source_rgb(cr_, 0.1, 0.1, 0.1);
    cairo_set_line_width(cr_, 2);
    bool first = true;
    for (const auto& in : tl_.intervals) {
      if (!in.sliced) continue;  // a short interval a bounded timeline passed through: joined across
      const double x0 = clamp_x(in.lo), x1 = clamp_x(in.hi), v = y(value(in));
      if (first) cairo_move_to(cr_, x0, v);
      else cairo_line_to(cr_, x0, v);
      cairo_line_to(cr_, x1, v);
      first = false;
    }
    cairo_stroke(cr_);
  }

  // A tick per critical point under the lower panel, coloured and labelled by index; the
  // essential events (and transitions) as dashed lines through both panels.
  void critical_marks() {
    const double bottom = kTop + 2 * panel_ + kGap;
    for (const auto& e : tl_.events) {
      if (e.role == TimelineEvent::Role::Cancelled) continue;
      const double xe = x(e.offset);
      cairo_set_source_rgba(cr_, 0.2, 0.2, 0.2, 0.35);
      cairo_set_line_width(cr_, 1);
      const double dash[] = {3, 3};
      cairo_set_dash(cr_, dash, 2, 0);
      cairo_move_to(cr_, xe, kTop);
      cairo_line_to(cr_, xe, bottom);
      cairo_stroke(cr_);
      cairo_set_dash(cr_, nullptr, 0, 0);
    }
    cairo_set_font_size(cr_, 10);
    double last_label = -1e9;
    for (const auto& p : tl_.critical) {
      const double xp = x(p.offset);
      index_colour(cr_, p.index);
      cairo_set_line_width(cr_, 2);
      cairo_move_to(cr_, xp, bottom);
      cairo_line_to(cr_, xp, bottom + 8);
      cairo_stroke(cr_);
      if (xp - last_label > 9) {
        const std::string label = p.index >= 0 ? std::to_string(p.index) : "?";
        cairo_move_to(cr_, xp - 3, bottom + 19);
        cairo_show_text(cr_, label.c_str());
        last_label = xp;
      }
    }
    // Offsets of the merged intervals' ends on the axis.
    cairo_set_source_rgb(cr_, 0.2, 0.2, 0.2);
    double last = -1e9;
    for (std::size_t k = 0; k + 1 < tl_.merged.size(); ++k) {
      const double v = tl_.events[tl_.merged[k].first_event].offset;
      const std::string label = short_number(v * labels_.scale);
      cairo_text_extents_t ext;
      cairo_text_extents(cr_, label.c_str(), &ext);
      const double xl = x(v) - ext.width / 2;
      if (xl < last + 6) continue;
      cairo_move_to(cr_, xl, bottom + 33);
      cairo_show_text(cr_, label.c_str());
      last = xl + ext.width;
    }
  }

  cairo_t* cr_;
  const Timeline& tl_;
  const TimelinePlotLabels& labels_;
  double lo_ = 0, hi_ = 1, panel_ = 100;
};

void paint(cairo_surface_t* surface, const Timeline& tl, const TimelinePlotLabels& labels) {
  cairo_t* cr = cairo_create(surface);
  Painter(cr, tl, labels).draw();
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  if (status != CAIRO_STATUS_SUCCESS) throw std::runtime_error(std::string("cairo: ") + cairo_status_to_string(status));
}

}  // namespace

void check_timeline_plot_path(const std::string& path) {
  if (!ends_with(path, ".png") && !ends_with(path, ".svg"))
    throw std::invalid_argument("-o " + path + ": the picture must end in .png or .svg");
  check_output_path(path);
}

void write_timeline_plot(const Timeline& tl, const std::string& path, const TimelinePlotLabels& labels,
                         OutputSet* set) {
  check_timeline_plot_path(path);
  if (tl.critical.empty()) throw std::invalid_argument("the timeline has no critical point to draw");
  const bool svg = ends_with(path, ".svg");
  const FileWriter write = [&](std::ostream& out) {
    cairo_surface_t* surface = svg ? cairo_svg_surface_create_for_stream(to_stream, &out, kWidth, kHeight)
                                   : cairo_image_surface_create(CAIRO_FORMAT_RGB24, int(kWidth), int(kHeight));
    std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> owned(surface, cairo_surface_destroy);
    paint(surface, tl, labels);
    if (svg) cairo_surface_finish(surface);
    else cairo_surface_write_to_png_stream(surface, to_stream, &out);
    if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error(std::string("cairo: ") + cairo_status_to_string(cairo_surface_status(surface)));
  };
  if (set) set->add(path, write);
  else write_file_atomically(path, write);
}

}  // namespace hs
