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

void offset_range(const TetComplex& c, ViewState& st) {
  st.lo = 1e300;
  st.hi = -1e300;
  for (const auto& x : c.position) {
    const double s = glm::dot(glm::dvec4(x), st.normal);
    st.lo = std::min(st.lo, s);
    st.hi = std::max(st.hi, s);
  }
}

// The panel's timeline: the merged intervals as bands along the offset, the Euler
// characteristic as a step line, a marker at the current offset, and the section there.
void draw_timeline(const Timeline& tl, bool current, float offset) {
  ImGui::Separator();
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

}  // namespace

void run_viewer(const TetComplex& c, const ViewerOptions& o) {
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

  ViewState st;
  st.normal = o.normal / glm::length(o.normal);
  st.backend = o.backend;
  offset_range(c, st);
  st.offset = o.offset_given ? o.offset : 0.5 * (st.lo + st.hi);
  st.camera.frame_projection(c, Hyperplane::make(st.normal, st.offset));
  if (o.camera) st.camera.set_view(*o.camera);
  std::unique_ptr<Engine> engine = make_engine(c, {st.backend});
  // The topology timeline of the current normal (t recomputes it after the normal turns).
  Timeline timeline = compute_timeline(*engine, Hyperplane::make(st.normal, 0.0));
  glm::dvec4 timeline_normal = st.normal;
  // The self-check, run the first time the crossing curves are shown (key c).
  std::optional<SelfCheck> check;
  bool show_crossings = o.crossings;
  CrossingCurves crossing;
  std::size_t near_misses = 0;
  bool crossings_stale = true;  // the section moved while the curves were hidden
  {
    auto drawer = std::make_unique<SurfaceDrawer>();
    Surface s;
    SurfaceTopology top;
    double slice_ms = 0.0, frame_ms = 0.0, sum_frame = 0.0, sum_slice = 0.0;
    int frame = 0, shots = 0;
    double last_x = 0, last_y = 0;
    std::map<int, bool> keys_down;
    auto t_prev = std::chrono::steady_clock::now();
    while (!glfwWindowShouldClose(window) && (o.frames <= 0 || frame < o.frames)) {
      glfwPollEvents();
      ImGuiIO& io = ImGui::GetIO();
      // Mouse: left drag orbits, right drag pans, wheel zooms (when the panel does not want it).
      double mx = 0, my = 0;
      glfwGetCursorPos(window, &mx, &my);
      if (!io.WantCaptureMouse) {
        if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) {
          st.camera.azimuth -= float(mx - last_x) * 0.4f;
          st.camera.elevation = std::clamp(st.camera.elevation + float(my - last_y) * 0.4f, -89.0f, 89.0f);
        }
        if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS) {
          st.camera.target.x -= float(mx - last_x) * 0.002f * st.camera.distance;
          st.camera.target.z += float(my - last_y) * 0.002f * st.camera.distance;
        }
        if (io.MouseWheel != 0.0f) st.camera.distance *= std::pow(0.9f, io.MouseWheel);
      }
      last_x = mx;
      last_y = my;
      // Keys: up/down move the offset, page up/down (or ] and [) jump to the next and previous
      // change of the section's topology, t recomputes the timeline for a turned normal, space
      // plays the sweep, w wireframe, c the self-intersection curves, p screenshot.
      auto pressed = [&](int key) {
        const bool down = glfwGetKey(window, key) == GLFW_PRESS;
        const bool was = keys_down[key];
        keys_down[key] = down;
        return down && !was;
      };
      if (!io.WantCaptureKeyboard) {
        const double step = 0.005 * (st.hi - st.lo);
        if (glfwGetKey(window, GLFW_KEY_UP) == GLFW_PRESS) st.offset += step, st.dirty = true;
        if (glfwGetKey(window, GLFW_KEY_DOWN) == GLFW_PRESS) st.offset -= step, st.dirty = true;
        if (pressed(GLFW_KEY_PAGE_UP) || pressed(GLFW_KEY_RIGHT_BRACKET))
          st.offset = timeline.next_change(float(st.offset)), st.dirty = true;
        if (pressed(GLFW_KEY_PAGE_DOWN) || pressed(GLFW_KEY_LEFT_BRACKET))
          st.offset = timeline.previous_change(float(st.offset)), st.dirty = true;
        if (pressed(GLFW_KEY_T) && timeline_normal != st.normal) {
          timeline = compute_timeline(*engine, Hyperplane::make(st.normal, 0.0));
          timeline_normal = st.normal;
        }
        if (pressed(GLFW_KEY_SPACE)) st.playing = !st.playing;
        if (pressed(GLFW_KEY_W)) st.wireframe = !st.wireframe;
        if (pressed(GLFW_KEY_C)) show_crossings = !show_crossings;
        if (pressed(GLFW_KEY_P)) {
          int w = 0, h = 0;
          glfwGetFramebufferSize(window, &w, &h);
          save_screenshot(w, h, "hyperslice-" + std::to_string(++shots) + ".png");
        }
        if (pressed(GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(window, 1);
      }
      if (st.playing) {
        st.offset += 0.004 * (st.hi - st.lo);
        if (st.offset > st.hi) st.offset = st.lo;
        st.dirty = true;
      }
      // Every frame slices anew (resident complex, reused buffers).
      const auto s0 = std::chrono::steady_clock::now();
      engine->slice(Hyperplane::make(st.normal, st.offset), s);
      slice_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - s0).count();
      const bool changed = st.dirty || crossings_stale;
      if (st.dirty) top = analyze(s), st.dirty = false;
      if (show_crossings && !check) check = run_selfcheck(*engine);
      // The curves and near misses of the section, again only when it has moved.
      crossings_stale = !show_crossings && (changed || crossings_stale);
      if (show_crossings && changed) {
        crossing = section_crossings(check->surface, Hyperplane::make(st.normal, st.offset));
        near_misses = find_near_misses(s, kNearMissFactor, &crossing).size();
      }

      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_Once);
      ImGui::Begin("hyperplane", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
      float off = float(st.offset);
      if (ImGui::SliderFloat("offset", &off, float(st.lo), float(st.hi))) st.offset = off, st.dirty = true;
      ImGui::Text("normal (%.3f, %.3f, %.3f, %.3f)", st.normal.x, st.normal.y, st.normal.z, st.normal.w);
      static const char* planes[6] = {"xy", "xz", "xw", "yz", "yw", "zw"};
      static const int axes[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
      for (int k = 0; k < 6; ++k) {
        ImGui::PushID(k);
        if (ImGui::Button("-")) st.normal = rotate(st.normal, axes[k][0], axes[k][1], -0.05), st.dirty = true;
        ImGui::SameLine();
        if (ImGui::Button("+")) st.normal = rotate(st.normal, axes[k][0], axes[k][1], 0.05), st.dirty = true;
        ImGui::SameLine();
        ImGui::Text("turn in %s", planes[k]);
        ImGui::PopID();
      }
      if (ImGui::Button("reset to w = const")) st.normal = glm::dvec4(0, 0, 0, 1), st.dirty = true;
      if (st.dirty) offset_range(c, st);
      ImGui::Checkbox("play sweep (space)", &st.playing);
      ImGui::Checkbox("wireframe (w)", &st.wireframe);
      ImGui::Checkbox("self-intersections (c)", &show_crossings);
      if (show_crossings && check) {
        if (check->embedded())
          ImGui::TextUnformatted("embedded: the complex does not cross itself");
        else
          ImGui::Text("crosses itself (white): %zu curves, length %.3g", crossing.curves, crossing.length);
        ImGui::Text("%zu near misses (components within %.0f mesh sizes)", near_misses, kNearMissFactor);
      }
      int backend = st.backend == Backend::Auto ? 0 : st.backend == Backend::OpenCL ? 1 : 2;
      if (ImGui::RadioButton("auto", &backend, 0) | ImGui::RadioButton("OpenCL", &backend, 1) |
          ImGui::RadioButton("sequential", &backend, 2)) {
        const Backend b = backend == 0 ? Backend::Auto : backend == 1 ? Backend::OpenCL : Backend::Serial;
        if (b != st.backend) engine = make_engine(c, {b}), st.backend = b;
      }
      ImGui::Separator();
      ImGui::Text("%lld tets, %zu cut, %zu triangles", static_cast<long long>(c.num_tets()), s.active_tets.size(),
                  s.num_triangles());
      ImGui::Text("Euler %lld, %lld components", static_cast<long long>(top.euler), static_cast<long long>(top.components));
      ImGui::Text("slice %.2f ms (%s), frame %.2f ms", slice_ms, engine->backend().c_str(), frame_ms);
      draw_timeline(timeline, timeline_normal == st.normal, float(st.offset));
      // The colour bar: orientation angle 0 (left) to pi (right), or the folded angle 0 to pi/2
      // on a non-orientable manifold.
      const bool folded = engine->folded_hue();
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

      int w = 0, h = 0;
      glfwGetFramebufferSize(window, &w, &h);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      drawer->draw(s, st.camera, std::max(w, 1), std::max(h, 1), st.wireframe,
                   show_crossings && check ? &crossing.lines : nullptr);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      ++frame;
      if (o.frames > 0 && frame == o.frames && !o.screenshot.empty()) save_screenshot(w, h, o.screenshot);
      glfwSwapBuffers(window);
      const auto now = std::chrono::steady_clock::now();
      frame_ms = std::chrono::duration<double, std::milli>(now - t_prev).count();
      t_prev = now;
      if (frame > 1) sum_frame += frame_ms, sum_slice += slice_ms;
    }
    if (!o.quiet && frame > 1)
      std::cerr << "viewer: " << frame << " frames at " << o.width << "x" << o.height << ", mean " << sum_frame / (frame - 1)
                << " ms per frame (" << 1000.0 * (frame - 1) / sum_frame << " fps), slicing " << sum_slice / (frame - 1)
                << " ms of it" << std::endl;
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
}

}  // namespace hs
