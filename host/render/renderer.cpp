#include "render/renderer.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace hs {

void Camera::frame(const glm::vec3& lo, const glm::vec3& hi) {
  target = 0.5f * (lo + hi);
  const float radius = std::max(0.5f * glm::length(hi - lo), 1e-3f);
  distance = 1.08f * radius / std::sin(0.5f * glm::radians(fov_degrees));
}

void Camera::frame_projection(const TetComplex& c, const Hyperplane& h) {
  frame_projection(c.position.data(), c.position.size(), h);
}

void Camera::frame_projection(const glm::vec4* position, std::size_t vertices, const Hyperplane& h) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (std::size_t v = 0; v < vertices; ++v) {
    const glm::vec4& x = position[v];
    const glm::vec3 p(glm::dot(x, h.e1), glm::dot(x, h.e2), glm::dot(x, h.e3));
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  frame(lo, hi);
}

void Camera::set_view(const CameraView& view) {
  azimuth = view.azimuth;
  elevation = view.elevation;
  if (view.distance > 0.0f) distance = view.distance;
}

namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 colour;
uniform mat4 view;
uniform mat4 projection;
uniform float depth_bias;
out vec3 shade;
void main() {
  vec4 eye = view * vec4(position, 1.0);
  vec3 n = normalize(mat3(view) * normal);
  // Lambert's cosine law with a headlight, two-sided (|n.l|), plus a little ambient light.
  float lambert = abs(dot(n, normalize(-eye.xyz)));
  shade = colour.rgb * (0.18 + 0.82 * lambert);
  gl_Position = projection * eye;
  gl_Position.z -= depth_bias * gl_Position.w;
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec3 shade;
uniform int flat_colour;
uniform vec3 line_colour;
out vec4 frag;
void main() {
  frag = flat_colour == 1 ? vec4(0.05, 0.05, 0.05, 1.0) : flat_colour == 2 ? vec4(line_colour, 1.0) : vec4(shade, 1.0);
}
)";

GLuint compile(GLenum kind, const char* src) {
  GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("shader compile failed: ") + log);
  }
  return s;
}

}  // namespace

SurfaceDrawer::SurfaceDrawer() {
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader), fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("shader link failed");
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glGenBuffers(1, &ebo_);
}

SurfaceDrawer::~SurfaceDrawer() {
  glDeleteBuffers(1, &vbo_);
  glDeleteBuffers(1, &ebo_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteProgram(program_);
}

void SurfaceDrawer::draw(const Surface& s, const Camera& cam, int width, int height, bool wireframe,
                         const Polylines* lines) {
  struct Vertex {
    float p[3], n[3];
    std::uint32_t rgba;
  };
  std::vector<Vertex> verts(s.num_vertices());
  for (std::size_t v = 0; v < verts.size(); ++v)
    verts[v] = {{s.position[v].x, s.position[v].y, s.position[v].z},
                {s.normal[v].x, s.normal[v].y, s.normal[v].z},
                s.rgba[v]};
  glViewport(0, 0, width, height);
  glClearColor(0.06f, 0.06f, 0.08f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_MULTISAMPLE);
  if (verts.empty()) return;
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(verts.size() * sizeof(Vertex)), verts.data(), GL_STREAM_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(s.triangles.size() * 4), s.triangles.data(), GL_STREAM_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(0));
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(12));
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Vertex), reinterpret_cast<void*>(24));
  for (GLuint a = 0; a < 3; ++a) glEnableVertexAttribArray(a);
  const float az = glm::radians(cam.azimuth), el = glm::radians(cam.elevation);
  // z is up: the section's third coordinate.
  const glm::vec3 eye =
      cam.target + cam.distance * glm::vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const glm::mat4 view = glm::lookAt(eye, cam.target, glm::vec3(0, 0, 1));
  const glm::mat4 proj = glm::perspective(glm::radians(cam.fov_degrees), float(width) / float(height),
                                          0.01f * cam.distance, 10.0f * cam.distance);
  glUseProgram(program_);
  glUniformMatrix4fv(glGetUniformLocation(program_, "view"), 1, GL_FALSE, glm::value_ptr(view));
  glUniformMatrix4fv(glGetUniformLocation(program_, "projection"), 1, GL_FALSE, glm::value_ptr(proj));
  glUniform1i(glGetUniformLocation(program_, "flat_colour"), 0);
  glUniform1f(glGetUniformLocation(program_, "depth_bias"), 0.0f);
  glDrawElements(GL_TRIANGLES, GLsizei(s.triangles.size()), GL_UNSIGNED_INT, nullptr);
  if (wireframe) {
    glUniform1i(glGetUniformLocation(program_, "flat_colour"), 1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1.0f, -1.0f);
    glDrawElements(GL_TRIANGLES, GLsizei(s.triangles.size()), GL_UNSIGNED_INT, nullptr);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }
  if (lines && !lines->empty()) {
    std::vector<Vertex> lv(lines->points.size());
    for (std::size_t v = 0; v < lv.size(); ++v)
      lv[v] = {{lines->points[v].x, lines->points[v].y, lines->points[v].z}, {0.0f, 0.0f, 1.0f}, 0xFFFFFFFFu};
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(lv.size() * sizeof(Vertex)), lv.data(), GL_STREAM_DRAW);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(lines->segments.size() * 4), lines->segments.data(), GL_STREAM_DRAW);
    glUniform1i(glGetUniformLocation(program_, "flat_colour"), 2);
    glUniform3fv(glGetUniformLocation(program_, "line_colour"), 1, kCrossingColour);
    // A crossing curve lies on two sheets at once: pulled towards the eye by a small fraction
    // of the depth range so that neither sheet hides it where it is in front.
    glUniform1f(glGetUniformLocation(program_, "depth_bias"), 0.002f);
    glDrawElements(GL_LINES, GLsizei(lines->segments.size()), GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
}

struct Renderer::Gl {
  GLuint msaa_fbo = 0, msaa_colour = 0, msaa_depth = 0, fbo = 0, colour = 0;
  ~Gl() {
    glDeleteRenderbuffers(1, &msaa_colour);
    glDeleteRenderbuffers(1, &msaa_depth);
    glDeleteRenderbuffers(1, &colour);
    glDeleteFramebuffers(1, &msaa_fbo);
    glDeleteFramebuffers(1, &fbo);
  }
};

Renderer::Renderer(int width, int height, int samples) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 8192 || height > 8192)
    throw std::runtime_error("--size must be between 1x1 and 8192x8192, got " + std::to_string(width) + "x" +
                             std::to_string(height));
  g_ = std::make_unique<Gl>();
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples = std::max(0, std::min(samples, max_samples));
  glGenFramebuffers(1, &g_->msaa_fbo);
  glGenRenderbuffers(1, &g_->msaa_colour);
  glGenRenderbuffers(1, &g_->msaa_depth);
  glBindFramebuffer(GL_FRAMEBUFFER, g_->msaa_fbo);
  glBindRenderbuffer(GL_RENDERBUFFER, g_->msaa_colour);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g_->msaa_colour);
  glBindRenderbuffer(GL_RENDERBUFFER, g_->msaa_depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, g_->msaa_depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("the multisampled framebuffer is incomplete");
  glGenFramebuffers(1, &g_->fbo);
  glGenRenderbuffers(1, &g_->colour);
  glBindFramebuffer(GL_FRAMEBUFFER, g_->fbo);
  glBindRenderbuffer(GL_RENDERBUFFER, g_->colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g_->colour);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("the resolve framebuffer is incomplete");
  drawer_ = std::make_unique<SurfaceDrawer>();
}

Renderer::~Renderer() {
  drawer_.reset();
  g_.reset();
}

Image Renderer::render(const Surface& s, const Camera& cam, bool wireframe, const Polylines* lines) {
  glBindFramebuffer(GL_FRAMEBUFFER, g_->msaa_fbo);
  drawer_->draw(s, cam, width_, height_, wireframe, lines);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, g_->msaa_fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, g_->fbo);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, g_->fbo);
  Image img(width_, height_);
  std::vector<std::uint8_t> rows(img.rgba.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  const std::size_t stride = 4 * static_cast<std::size_t>(width_);
  for (int y = 0; y < height_; ++y)  // GL's rows start at the bottom
    std::copy(rows.begin() + std::ptrdiff_t(stride * (height_ - 1 - y)), rows.begin() + std::ptrdiff_t(stride * (height_ - y)),
              img.rgba.begin() + std::ptrdiff_t(stride * y));
  if (glGetError() != GL_NO_ERROR) throw std::runtime_error("OpenGL reported an error while rendering");
  return img;
}

}  // namespace hs
