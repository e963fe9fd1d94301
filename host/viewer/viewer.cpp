#include "viewer/viewer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "common/colour.h"
#include "render/image.h"
#include "render/renderer.h"
#include "topology/selfcheck.h"
#include "topology/timeline.h"

namespace hs {

namespace {

// Turns n by `angle` radians in the coordinate plane (i, j).
glm::dvec4 rotate(glm::dvec4 n, int i, int j, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), a = n[i], b = n[j];
  n[i] = c * a - s * b;
  n[j] = s * a + c * b;
  return n / glm::length(n);
}

struct Glfw {
  Glfw() {
    if (!glfwInit()) throw std::runtime_error("cannot open a window (no display?): use 'hyperslice render' for pictures without one");
  }
  ~Glfw() { glfwTerminate(); }
};

void save_screenshot(int w, int h, const std::string& path) {
  Image img(w, h);
  std::vector<std::uint8_t> rows(img.rgba.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  const std::size_t stride = 4 * static_cast<std::size_t>(w);
  for (int y = 0; y < h; ++y)
    std::copy(rows.begin() + std::ptrdiff_t(stride * (h - 1 - y)), rows.begin() + std::ptrdiff_t(stride * (h - y)),
              img.rgba.begin() + std::ptrdiff_t(stride * y));
  write_png(img, path);
}

struct ViewState {
  glm::dvec4 normal;
  double offset = 0.0, lo = 0.0, hi = 1.0;
  bool playing = false, wireframe = false, dirty = true;
  Backend backend = Backend::Auto;
  Camera camera;
};

void offset_range(const ComplexFile& c, ViewState& st) {
  st.lo = 1e300;
  st.hi = -1e300;
  for (std::int64_t v = 0; v < c.num_vertices(); ++v) {
    const double s = glm::dot(glm::dvec4(c.position()[v]), st.normal);
    st.lo = std::min(st.lo, s);
    st.hi = std::max(st.hi, s);
  }
}

// The panel's timeline: the merged intervals as bands along the offset, the Euler
// characteristic as a step line, a marker at the current offset, and the section there.
void draw_timeline(const Timeline& tl, bool ready, bool current, float offset) {
  ImGui::Separator();
  if (!ready) {
    ImGui::TextUnformatted("timeline: computed after the first frame");
    return;
  }
  if (!current) {
    ImGui::TextUnformatted("timeline: for another normal (t recomputes it)");
    return;
  }
  const float lo = tl.critical.front().offset, hi = tl.critical.back().offset;
  const float pad = 0.04f * std::max(hi - lo, 1e-6f), x0 = lo - pad, x1 = hi + pad;
  const float width = 260.0f, height = 46.0f;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const auto x = [&](float d) { return p.x + width * std::clamp((d - x0) / (x1 - x0), 0.0f, 1.0f); };
  std::int64_t e_lo = 0, e_hi = 0;
  for (const auto& in : tl.intervals) e_lo = std::min(e_lo, in.shape.euler), e_hi = std::max(e_hi, in.shape.euler);
  const auto y = [&](std::int64_t e) {
    return p.y + height - 4.0f - (height - 8.0f) * float(e - e_lo) / float(std::max<std::int64_t>(1, e_hi - e_lo));
  };
  for (std::size_t k = 0; k < tl.merged.size(); ++k)
    dl->AddRectFilled(ImVec2(x(tl.merged[k].lo), p.y), ImVec2(x(tl.merged[k].hi), p.y + height),
                      k % 2 ? IM_COL32(70, 80, 110, 255) : IM_COL32(50, 55, 70, 255));
  for (const auto& in : tl.intervals)
    if (in.sliced)
      dl->AddLine(ImVec2(x(in.lo), y(in.shape.euler)), ImVec2(x(in.hi), y(in.shape.euler)), IM_COL32(230, 230, 230, 255), 1.5f);
  dl->AddLine(ImVec2(x(offset), p.y), ImVec2(x(offset), p.y + height), IM_COL32(255, 200, 40, 255), 2.0f);
  ImGui::Dummy(ImVec2(width, height + 2));
  const std::size_t k = tl.merged_at(offset);
  if (k < tl.merged.size())
    ImGui::Text("section: %s, offset in (%.3g, %.3g]", tl.merged[k].shape.describe().c_str(), tl.merged[k].lo,
                tl.merged[k].hi);
  else
    ImGui::TextUnformatted("section: in a transition (several close critical points)");
  ImGui::TextUnformatted("page up / down, ] / [: next / previous change");
}

// One window's session: the view, the engine, the timeline and the self-check, and what each
// frame does in turn (input, slicing, the panel, drawing).
class Session {
 public:
  Session(const ComplexFile& c, const ViewerOptions& o, GLFWwindow* window) : c_(c), o_(o), window_(window) {
    st_.normal = o.normal / glm::length(o.normal);
    st_.backend = o.backend;
    offset_range(c, st_);
    st_.offset = o.offset_given ? o.offset : 0.5 * (st_.lo + st_.hi);
    st_.camera.frame_projection(c.position(), static_cast<std::size_t>(c.num_vertices()),
                                Hyperplane::make(st_.normal, st_.offset));
    if (o.camera) st_.camera.set_view(*o.camera);
    engine_ = make_engine(c, {st_.backend});
    show_crossings_ = o.crossings;
  }

  // Runs frames until the window closes (or o.frames of them), then reports the mean times.
  void run() {
    auto t_prev = std::chrono::steady_clock::now();
    while (!glfwWindowShouldClose(window_) && (o_.frames <= 0 || frame_ < o_.frames)) {
      glfwPollEvents();
      ImGuiIO& io = ImGui::GetIO();
      if (!io.WantCaptureMouse) mouse();
      glfwGetCursorPos(window_, &last_x_, &last_y_);
      if (!io.WantCaptureKeyboard) keys();
      if (st_.playing) {
        st_.offset += 0.004 * (st_.hi - st_.lo);
        if (st_.offset > st_.hi) st_.offset = st_.lo;
        st_.dirty = true;
      }
      // The topology timeline of the current normal (t recomputes it after the normal turns)
      // once the first frame is on screen: it reads every vertex's link, seconds at the
      // paper's size, and the first frame does not need it.
      if (frame_ == 1 && !timeline_ready_) timeline();
      slice();
      panel();
      draw();
      const auto now = std::chrono::steady_clock::now();
      frame_ms_ = std::chrono::duration<double, std::milli>(now - t_prev).count();
      t_prev = now;
      if (frame_ > 1) sum_frame_ += frame_ms_, sum_slice_ += slice_ms_;
    }
    if (!o_.quiet && frame_ > 1)
      std::cerr << "viewer: " << frame_ << " frames at " << o_.width << "x" << o_.height << ", mean "
                << sum_frame_ / (frame_ - 1) << " ms per frame (" << 1000.0 * (frame_ - 1) / sum_frame_
                << " fps), slicing " << sum_slice_ / (frame_ - 1) << " ms of it" << std::endl;
  }

 private:
  // Mouse: left drag orbits, right drag pans, wheel zooms (when the panel does not want it).
  void mouse() {
    double mx = 0, my = 0;
    glfwGetCursorPos(window_, &mx, &my);
    Camera& cam = st_.camera;
    if (glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) {
      cam.azimuth -= float(mx - last_x_) * 0.4f;
      cam.elevation = std::clamp(cam.elevation + float(my - last_y_) * 0.4f, -89.0f, 89.0f);
    }
    if (glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS) {
      cam.target.x -= float(mx - last_x_) * 0.002f * cam.distance;
      cam.target.z += float(my - last_y_) * 0.002f * cam.distance;
    }
    const ImGuiIO& io = ImGui::GetIO();
    if (io.MouseWheel != 0.0f) cam.distance *= std::pow(0.9f, io.MouseWheel);
  }

  bool pressed(int key) {
    const bool down = glfwGetKey(window_, key) == GLFW_PRESS;
    const bool was = keys_down_[key];
    keys_down_[key] = down;
    return down && !was;
  }

  // Keys: up/down move the offset, page up/down (or ] and [) jump to the next and previous
  // change of the section's topology, t recomputes the timeline for a turned normal, space
  // plays the sweep, w wireframe, c the self-intersection curves, p screenshot.
  void keys() {
    const double step = 0.005 * (st_.hi - st_.lo);
    if (glfwGetKey(window_, GLFW_KEY_UP) == GLFW_PRESS) st_.offset += step, st_.dirty = true;
    if (glfwGetKey(window_, GLFW_KEY_DOWN) == GLFW_PRESS) st_.offset -= step, st_.dirty = true;
    if (pressed(GLFW_KEY_PAGE_UP) || pressed(GLFW_KEY_RIGHT_BRACKET))
      st_.offset = timeline().next_change(float(st_.offset)), st_.dirty = true;
    if (pressed(GLFW_KEY_PAGE_DOWN) || pressed(GLFW_KEY_LEFT_BRACKET))
      st_.offset = timeline().previous_change(float(st_.offset)), st_.dirty = true;
    if (pressed(GLFW_KEY_T) && timeline_normal_ != st_.normal) {
      timeline_ = compute_timeline(*engine_, Hyperplane::make(st_.normal, 0.0));
      timeline_normal_ = st_.normal;
    }
    if (pressed(GLFW_KEY_SPACE)) st_.playing = !st_.playing;
    if (pressed(GLFW_KEY_W)) st_.wireframe = !st_.wireframe;
    if (pressed(GLFW_KEY_C)) show_crossings_ = !show_crossings_;
    if (pressed(GLFW_KEY_P)) {
      int w = 0, h = 0;
      glfwGetFramebufferSize(window_, &w, &h);
      save_screenshot(w, h, "hyperslice-" + std::to_string(++shots_) + ".png");
    }
    if (pressed(GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(window_, 1);
  }

  // Every frame slices anew (resident complex, reused buffers); the topology, the curves and
  // the near misses only when the section has moved.
  void slice() {
    const auto s0 = std::chrono::steady_clock::now();
    engine_->slice(Hyperplane::make(st_.normal, st_.offset), s_);
    slice_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - s0).count();
    const bool changed = st_.dirty || crossings_stale_;
    if (st_.dirty) top_ = analyze(s_), st_.dirty = false;
    if (show_crossings_ && !check_) check_ = run_selfcheck(*engine_);  // the first time they are shown
    crossings_stale_ = !show_crossings_ && (changed || crossings_stale_);
    if (show_crossings_ && changed) {
      crossing_ = section_crossings(check_->surface, Hyperplane::make(st_.normal, st_.offset));
      near_misses_ = find_near_misses(s_, kNearMissFactor, &crossing_).size();
    }
  }

  // The hyperplane's controls: offset, turns of the normal, the modes and the backend.
  void controls() {
    float off = float(st_.offset);
    if (ImGui::SliderFloat("offset", &off, float(st_.lo), float(st_.hi))) st_.offset = off, st_.dirty = true;
    ImGui::Text("normal (%.3f, %.3f, %.3f, %.3f)", st_.normal.x, st_.normal.y, st_.normal.z, st_.normal.w);
    static const char* planes[6] = {"xy", "xz", "xw", "yz", "yw", "zw"};
    static const int axes[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for (int k = 0; k < 6; ++k) {
      ImGui::PushID(k);
      if (ImGui::Button("-")) st_.normal = rotate(st_.normal, axes[k][0], axes[k][1], -0.05), st_.dirty = true;
      ImGui::SameLine();
      if (ImGui::Button("+")) st_.normal = rotate(st_.normal, axes[k][0], axes[k][1], 0.05), st_.dirty = true;
      ImGui::SameLine();
      ImGui::Text("turn in %s", planes[k]);
      ImGui::PopID();
    }
    if (ImGui::Button("reset to w = const")) st_.normal = glm::dvec4(0, 0, 0, 1), st_.dirty = true;
    if (st_.dirty) offset_range(c_, st_);
    ImGui::Checkbox("play sweep (space)", &st_.playing);
    ImGui::Checkbox("wireframe (w)", &st_.wireframe);
    ImGui::Checkbox("self-intersections (c)", &show_crossings_);
    if (show_crossings_ && check_) {
      if (check_->embedded())
        ImGui::TextUnformatted("embedded: the complex does not cross itself");
      else
        ImGui::Text("crosses itself (white): %zu curves, length %.3g", crossing_.curves, crossing_.length);
      ImGui::Text("%zu near misses (components within %.0f mesh sizes)", near_misses_, kNearMissFactor);
    }
    int backend = st_.backend == Backend::Auto ? 0 : st_.backend == Backend::OpenCL ? 1 : 2;
    if (ImGui::RadioButton("auto", &backend, 0) | ImGui::RadioButton("OpenCL", &backend, 1) |
        ImGui::RadioButton("sequential", &backend, 2)) {
      const Backend b = backend == 0 ? Backend::Auto : backend == 1 ? Backend::OpenCL : Backend::Serial;
      if (b != st_.backend) engine_ = make_engine(c_, {b}), st_.backend = b;
    }
  }

  // The panel: the controls, the section's counts and times, the timeline and the colour bar.
  void panel() {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_Once);
    ImGui::Begin("hyperplane", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    controls();
    ImGui::Separator();
    ImGui::Text("%lld tets, %zu cut, %zu triangles", static_cast<long long>(c_.num_tets()), s_.active_tets.size(),
                s_.num_triangles());
    ImGui::Text("Euler %lld, %lld components", static_cast<long long>(top_.euler),
                static_cast<long long>(top_.components));
    ImGui::Text("slice %.2f ms (%s), frame %.2f ms", slice_ms_, engine_->backend().c_str(), frame_ms_);
    draw_timeline(timeline_, timeline_ready_, timeline_normal_ == st_.normal, float(st_.offset));
    // The colour bar: orientation angle 0 (left) to pi (right), or the folded angle 0 to pi/2
    // on a non-orientable manifold.
    const bool folded = engine_->folded_hue();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 p = ImGui::GetCursorScreenPos();
    for (int i = 0; i < 64; ++i) {
      const std::uint32_t col = hs_angle_rgba((folded ? 0.5f : 1.0f) * HS_PI * float(i) / 63.0f);
      dl->AddRectFilled(ImVec2(p.x + 3.0f * float(i), p.y), ImVec2(p.x + 3.0f * float(i + 1), p.y + 12), col);
    }
    ImGui::Dummy(ImVec2(192, 14));
    ImGui::Text(folded ? "folded angle min(t, pi - t): 0 ... pi/4 ... pi/2" : "angle 0 ... pi/2 ... pi");
    ImGui::End();
    ImGui::Render();
  }

  void draw() {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    drawer_->draw(s_, st_.camera, std::max(w, 1), std::max(h, 1), st_.wireframe,
                  show_crossings_ && check_ ? &crossing_.lines : nullptr);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    ++frame_;
    if (o_.frames > 0 && frame_ == o_.frames && !o_.screenshot.empty()) save_screenshot(w, h, o_.screenshot);
    glfwSwapBuffers(window_);
  }

  // The timeline, computed on first use.
  const Timeline& timeline() {
    if (!timeline_ready_) {
      timeline_ = compute_timeline(*engine_, Hyperplane::make(st_.normal, 0.0));
      timeline_normal_ = st_.normal;
      timeline_ready_ = true;
    }
    return timeline_;
  }

  const ComplexFile& c_;
  bool timeline_ready_ = false;
  const ViewerOptions& o_;
  GLFWwindow* window_;
  ViewState st_;
  std::unique_ptr<Engine> engine_;
  Timeline timeline_;
  glm::dvec4 timeline_normal_{0.0};
  std::optional<SelfCheck> check_;  // run the first time the crossing curves are shown (key c)
  bool show_crossings_ = false;
  CrossingCurves crossing_;
  std::size_t near_misses_ = 0;
  bool crossings_stale_ = true;  // the section moved while the curves were hidden
  std::unique_ptr<SurfaceDrawer> drawer_ = std::make_unique<SurfaceDrawer>();
  Surface s_;
  SurfaceTopology top_;
  double slice_ms_ = 0.0, frame_ms_ = 0.0, sum_frame_ = 0.0, sum_slice_ = 0.0;
  int frame_ = 0, shots_ = 0;
  double last_x_ = 0, last_y_ = 0;
  std::map<int, bool> keys_down_;
};

}  // namespace

void run_viewer(const ComplexFile& c, const ViewerOptions& o) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland))
    throw std::runtime_error("no display (DISPLAY is not set): use 'hyperslice render' for pictures without a window");
  Glfw glfw;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_SAMPLES, o.samples);
  GLFWwindow* window = glfwCreateWindow(o.width, o.height, "hyperslice", nullptr, nullptr);
  if (!window) throw std::runtime_error("cannot open an OpenGL 3.3 window: use 'hyperslice render' for pictures without one");
  glfwMakeContextCurrent(window);
  glfwSwapInterval(0);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  {
    Session session(c, o, window);  // its GL objects go before the context
    session.run();
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
}

}  // namespace hs
