#include "fish/render/gl/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "fish/sim/metrics.h"
#include "gl_api.h"

namespace fish::render::gl {
namespace {

// Water colours: the background's gradient (top, bottom) and the fog the distance fades into.
constexpr std::array<float, 3> kWaterTop{0.18f, 0.42f, 0.55f};
constexpr std::array<float, 3> kWaterBottom{0.03f, 0.12f, 0.20f};
constexpr std::array<float, 3> kFog{0.08f, 0.25f, 0.36f};

const char* kSkinVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in float a_fin;
uniform mat4 u_vp;
out vec3 v_pos;
out vec3 v_normal;
out vec2 v_uv;
out float v_fin;
void main() {
  v_pos = a_pos;
  v_normal = a_normal;
  v_uv = a_uv;
  v_fin = a_fin;
  gl_Position = u_vp * vec4(a_pos, 1.0);
}
)";

// Two-sided Lambert + Blinn-Phong from a light above, a little light from below (scattered by
// the water), fog by distance from the eye.
const char* kSkinFs = R"(#version 330 core
in vec3 v_pos;
in vec3 v_normal;
in vec2 v_uv;
in float v_fin;
uniform sampler2D u_texture;
uniform int u_textured;
uniform float u_fin_tint;
uniform vec3 u_eye;
uniform vec3 u_fog;
uniform float u_fog_density;
out vec4 frag;
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 base = u_textured != 0 ? texture(u_texture, v_uv).rgb : vec3(0.55, 0.6, 0.62);
  base = mix(base, vec3(0.9, 0.5, 0.22) * (0.6 + 0.5 * base.g), u_fin_tint * v_fin);
  vec3 l = normalize(vec3(0.3, 1.0, 0.45));
  vec3 view = normalize(u_eye - v_pos);
  float diffuse = max(dot(n, l), 0.0) + 0.25 * max(dot(n, -l), 0.0);
  float spec = pow(max(dot(n, normalize(l + view)), 0.0), 40.0) * (1.0 - v_fin);
  vec3 c = base * (0.35 + 0.8 * diffuse) + vec3(0.35) * spec;
  float fog = 1.0 - exp(-u_fog_density * length(u_eye - v_pos));
  frag = vec4(mix(c, u_fog, clamp(fog, 0.0, 1.0)), 1.0);
}
)";

const char* kLineVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec4 a_color;
uniform mat4 u_vp;
uniform float u_point_size;
out vec4 v_color;
out vec3 v_pos;
void main() {
  v_color = a_color;
  v_pos = a_pos;
  gl_Position = u_vp * vec4(a_pos, 1.0);
  gl_PointSize = u_point_size;
}
)";

const char* kLineFs = R"(#version 330 core
in vec4 v_color;
in vec3 v_pos;
uniform vec3 u_eye;
uniform vec3 u_fog;
uniform float u_fog_density;
out vec4 frag;
void main() {
  float fog = 1.0 - exp(-u_fog_density * length(u_eye - v_pos));
  frag = vec4(mix(v_color.rgb, u_fog, clamp(fog, 0.0, 1.0)), v_color.a);
}
)";

// A full-screen triangle with the water's vertical gradient.
const char* kBackgroundVs = R"(#version 330 core
out float v_y;
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  v_y = 0.5 * (p.y + 1.0);
  gl_Position = vec4(p, 0.999, 1.0);
}
)";
const char* kBackgroundFs = R"(#version 330 core
in float v_y;
uniform vec3 u_top;
uniform vec3 u_bottom;
out vec4 frag;
void main() { frag = vec4(mix(u_bottom, u_top, clamp(v_y, 0.0, 1.0)), 1.0); }
)";

sim::Result<GLuint> Compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (ok == 0) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    return sim::Error{std::string("GL: shader compilation failed: ") + log};
  }
  return s;
}

sim::Result<GLuint> Link(const char* vs, const char* fs) {
  auto v = Compile(GL_VERTEX_SHADER, vs);
  if (!v.ok()) return v.error();
  auto f = Compile(GL_FRAGMENT_SHADER, fs);
  if (!f.ok()) return f.error();
  const GLuint p = glCreateProgram();
  glAttachShader(p, v.value());
  glAttachShader(p, f.value());
  glLinkProgram(p);
  glDeleteShader(v.value());
  glDeleteShader(f.value());
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (ok == 0) {
    char log[2048];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    glDeleteProgram(p);
    return sim::Error{std::string("GL: program link failed: ") + log};
  }
  return p;
}

// Blue (relaxed) to red (fully contracted).
std::array<float, 4> ActivationColor(double a) {
  const auto t = static_cast<float>(std::clamp(a, 0.0, 1.0));
  return {0.2f + 0.8f * t, 0.45f * (1 - t) + 0.15f, 1.0f - 0.9f * t, 1.0f};
}

}  // namespace

struct Renderer::Impl {
  GLuint skin_program = 0, line_program = 0, background_program = 0;
  GLuint skin_vao = 0, skin_vbo[4] = {}, skin_ibo = 0;
  GLuint line_vao = 0, line_vbo = 0;
  GLuint empty_vao = 0;
  GLuint texture = 0;
  // Every fish's skin, staged into one set of streams: positions, normals, uvs, fin flag; and
  // its triangles in two lists: drawn with back faces culled (the closed body and caudal skin,
  // when culling) and drawn whole (the thin fins, and everything when not culling).
  std::vector<float> stage[4];
  std::vector<std::uint32_t> closed, open;
  size_t closed_count = 0, open_count = 0;  // the uploaded lists' sizes
  std::vector<float> lines;                 // x y z r g b a per vertex

  // Appends one skin to the staged streams: its triangles (those of the fins too when fins),
  // indices offset by the vertices staged before it; with cull, the fins' into the open list.
  void StageSkin(const SkinMesh& mesh, bool fins, bool cull) {
    const auto base = static_cast<std::uint32_t>(stage[0].size() / 3);
    stage[0].insert(stage[0].end(), mesh.positions.begin(), mesh.positions.end());
    stage[1].insert(stage[1].end(), mesh.normals.begin(), mesh.normals.end());
    stage[2].insert(stage[2].end(), mesh.uvs.begin(), mesh.uvs.end());
    const size_t fin_start = stage[3].size();
    stage[3].resize(fin_start + static_cast<size_t>(mesh.num_vertices()), 0.0f);
    for (const SkinMesh::Range& r : mesh.ranges) {
      const bool fin = r.kind == PatchKind::kFin;
      if (fin)
        std::fill_n(stage[3].begin() + static_cast<std::ptrdiff_t>(fin_start) + r.first_vertex,
                    r.num_vertices, 1.0f);
      if (fin && !fins) continue;
      std::vector<std::uint32_t>& to = cull && !fin ? closed : open;
      const auto first = mesh.indices.begin() + r.first_index;
      for (auto it = first; it != first + r.num_indices; ++it) to.push_back(base + *it);
    }
  }

  // Uploads the staged skins (and empties the stage): the closed list, then the open one.
  void UploadSkins() {
    glBindVertexArray(skin_vao);
    for (int a = 0; a < 4; ++a) {
      glBindBuffer(GL_ARRAY_BUFFER, skin_vbo[a]);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(stage[a].size() * sizeof(float)),
                   stage[a].data(), GL_STREAM_DRAW);
      stage[a].clear();
    }
    closed_count = closed.size();
    open_count = open.size();
    closed.insert(closed.end(), open.begin(), open.end());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, skin_ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(closed.size() * sizeof(std::uint32_t)), closed.data(),
                 GL_STREAM_DRAW);
    closed.clear();
    open.clear();
  }

  // Draws the uploaded skins: the closed list with back faces culled, then the open list.
  void DrawUploadedSkins() {
    if (closed_count > 0) {
      glEnable(GL_CULL_FACE);
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(closed_count), GL_UNSIGNED_INT, nullptr);
      glDisable(GL_CULL_FACE);
    }
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(open_count), GL_UNSIGNED_INT,
                   reinterpret_cast<void*>(closed_count * sizeof(std::uint32_t)));
  }

  void Line(const Vec3& a, const Vec3& b, const std::array<float, 4>& c) {
    for (const Vec3* p : {&a, &b}) {
      lines.insert(lines.end(), {static_cast<float>(p->x()), static_cast<float>(p->y()),
                                 static_cast<float>(p->z())});
      lines.insert(lines.end(), c.begin(), c.end());
    }
  }
  void Point(const Vec3& a, const std::array<float, 4>& c) {
    lines.insert(lines.end(),
                 {static_cast<float>(a.x()), static_cast<float>(a.y()), static_cast<float>(a.z())});
    lines.insert(lines.end(), c.begin(), c.end());
  }

  // Draws lines (GL_LINES) or points from the staged vertex list, then clears it.
  void FlushLines(GLenum mode, float point_size) {
    if (lines.empty()) return;
    glUseProgram(line_program);
    glUniform1f(glGetUniformLocation(line_program, "u_point_size"), point_size);
    glBindVertexArray(line_vao);
    glBindBuffer(GL_ARRAY_BUFFER, line_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lines.size() * sizeof(float)),
                 lines.data(), GL_STREAM_DRAW);
    glDrawArrays(mode, 0, static_cast<GLsizei>(lines.size() / 7));
    lines.clear();
  }

  // The water's vertical gradient over the whole viewport (no depth test).
  void DrawBackground() {
    glDisable(GL_DEPTH_TEST);
    glUseProgram(background_program);
    glUniform3fv(glGetUniformLocation(background_program, "u_top"), 1, kWaterTop.data());
    glUniform3fv(glGetUniformLocation(background_program, "u_bottom"), 1, kWaterBottom.data());
    glBindVertexArray(empty_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }

  // View-projection, eye and fog of the camera into the skin and line programs; aspect is
  // width / height, L the body length (length units).
  void SetCamera(const Camera& camera, double aspect, double L) {
    const double distance = (camera.eye - camera.target).norm();
    const std::array<float, 16> vp =
        ViewProjection(camera, aspect, 0.02 * distance, 50.0 * distance + 10 * L);
    const std::array<float, 3> eye{static_cast<float>(camera.eye.x()),
                                   static_cast<float>(camera.eye.y()),
                                   static_cast<float>(camera.eye.z())};
    // Fog: half the light is lost over about 4 camera distances.
    const auto fog_density = static_cast<float>(0.17 / std::max(distance, 1e-9));
    for (GLuint p : {skin_program, line_program}) {
      glUseProgram(p);
      glUniformMatrix4fv(glGetUniformLocation(p, "u_vp"), 1, GL_FALSE, vp.data());
      glUniform3fv(glGetUniformLocation(p, "u_eye"), 1, eye.data());
      glUniform3fv(glGetUniformLocation(p, "u_fog"), 1, kFog.data());
      glUniform1f(glGetUniformLocation(p, "u_fog_density"), fog_density);
    }
  }

  // Floor grid at height y: one body length L per square around the point looked at, at least
  // 12 squares each way and as many as the camera is body lengths away (a school's view).
  void DrawFloor(const Camera& camera, double y, double L) {
    const double cx = std::round(camera.target.x() / L) * L,
                 cz = std::round(camera.target.z() / L) * L;
    const double distance_bl = (camera.eye - camera.target).norm() / L;
    const int n = std::max(12, static_cast<int>(std::ceil(std::min(distance_bl, 500.0))));
    const std::array<float, 4> grid{0.35f, 0.55f, 0.6f, 1.0f};
    for (int k = -n; k <= n; ++k) {
      Line(Vec3(cx + k * L, y, cz - n * L), Vec3(cx + k * L, y, cz + n * L), grid);
      Line(Vec3(cx - n * L, y, cz + k * L), Vec3(cx + n * L, y, cz + k * L), grid);
    }
    FlushLines(GL_LINES, 1.0f);
  }

  // Every fish's trail of the centre of mass, and its shadow line on the floor.
  void DrawTrails(const Frame& frame) {
    for (const FishFrame& f : frame.fish) {
      if (f.trail == nullptr || f.trail->size() < 2) continue;
      const std::vector<Vec3>& t = *f.trail;
      for (size_t i = 1; i < t.size(); ++i) {
        Line(t[i - 1], t[i], {1.0f, 0.85f, 0.3f, 1.0f});
        Line(Vec3(t[i - 1].x(), frame.floor_y, t[i - 1].z()),
             Vec3(t[i].x(), frame.floor_y, t[i].z()), {0.9f, 0.7f, 0.25f, 1.0f});
      }
    }
    FlushLines(GL_LINES, 1.0f);
  }

  // Every fish's skin: one buffer, one draw call (two with culling). One fish is drawn as
  // before fishsim drew many: every triangle, in patch order, no culling (the golden picture).
  // Several fish cull the back faces of the closed body and caudal skin, which are hidden by
  // its front faces: on llvmpipe that halves the triangles binned (docs/display.md "Many fish").
  void DrawSkins(const Frame& frame, const DrawOptions& options) {
    const bool cull = frame.fish.size() > 1 && !options.wireframe;
    for (const FishFrame& f : frame.fish)
      if (f.skin != nullptr) StageSkin(*f.skin, options.fins, cull);
    if (stage[0].empty()) return;
    UploadSkins();
    SkinState(options);
    DrawUploadedSkins();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }

  void SkinState(const DrawOptions& options) {
    glUseProgram(skin_program);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture);
    glUniform1i(glGetUniformLocation(skin_program, "u_texture"), 0);
    glUniform1i(glGetUniformLocation(skin_program, "u_textured"), options.texture ? 1 : 0);
    glUniform1f(glGetUniformLocation(skin_program, "u_fin_tint"),
                options.fin_tint || !options.texture ? 0.75f : 0.0f);
    glBindVertexArray(skin_vao);
    if (options.wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  }

  // Overlay over the skins: every fish's units by class (cross grey, other green, muscles blue
  // -> red with activation), then every fish's nodes; height sizes the points (pixels).
  void DrawOverlay(const Frame& frame, int height) {
    glDisable(GL_DEPTH_TEST);
    for (const FishFrame& f : frame.fish) StageUnits(*f.model, *f.state);
    FlushLines(GL_LINES, 1.0f);
    glEnable(GL_PROGRAM_POINT_SIZE);
    for (const FishFrame& f : frame.fish)
      for (Eigen::Index i = 0; i < f.state->positions.rows(); ++i)
        Point(f.state->positions.row(i).transpose(), {1.0f, 1.0f, 0.9f, 1.0f});
    FlushLines(GL_POINTS, std::max(3.0f, static_cast<float>(height) / 150.0f));
    glEnable(GL_DEPTH_TEST);
  }

  void StageUnits(const sim::FishModel& model, const sim::FishState& state) {
    std::vector<double> unit_activation(model.units.size(), -1.0);
    for (const sim::Muscle& mu : model.muscles)
      unit_activation[static_cast<size_t>(mu.unit)] = state.activation.at(mu.segment, mu.side);
    for (size_t u = 0; u < model.units.size(); ++u) {
      const sim::Unit& unit = model.units[u];
      std::array<float, 4> c{0.6f, 0.6f, 0.6f, 1.0f};
      if (unit.unit_class == sim::UnitClass::kOther) c = {0.45f, 0.85f, 0.5f, 1.0f};
      if (unit.unit_class == sim::UnitClass::kMuscle) c = ActivationColor(unit_activation[u]);
      Line(state.positions.row(unit.i).transpose(), state.positions.row(unit.j).transpose(), c);
    }
  }
};

sim::Result<std::unique_ptr<Renderer>> Renderer::Create(const Image& texture) {
  std::unique_ptr<Renderer> r(new Renderer());
  r->impl_ = std::make_unique<Impl>();
  Impl& m = *r->impl_;
  auto skin = Link(kSkinVs, kSkinFs);
  if (!skin.ok()) return skin.error();
  auto line = Link(kLineVs, kLineFs);
  if (!line.ok()) return line.error();
  auto background = Link(kBackgroundVs, kBackgroundFs);
  if (!background.ok()) return background.error();
  m.skin_program = skin.value();
  m.line_program = line.value();
  m.background_program = background.value();

  glGenVertexArrays(1, &m.skin_vao);
  glBindVertexArray(m.skin_vao);
  glGenBuffers(4, m.skin_vbo);
  const GLint sizes[4] = {3, 3, 2, 1};
  for (GLuint a = 0; a < 4; ++a) {
    glBindBuffer(GL_ARRAY_BUFFER, m.skin_vbo[a]);
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, 0, nullptr);
  }
  glGenBuffers(1, &m.skin_ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.skin_ibo);

  glGenVertexArrays(1, &m.line_vao);
  glBindVertexArray(m.line_vao);
  glGenBuffers(1, &m.line_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, m.line_vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 7 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  glGenVertexArrays(1, &m.empty_vao);

  glGenTextures(1, &m.texture);
  r->SetTexture(texture);
  glBindVertexArray(0);
  return r;
}

Renderer::~Renderer() {
  if (!impl_) return;
  Impl& m = *impl_;
  glDeleteTextures(1, &m.texture);
  glDeleteBuffers(4, m.skin_vbo);
  glDeleteBuffers(1, &m.skin_ibo);
  glDeleteBuffers(1, &m.line_vbo);
  glDeleteVertexArrays(1, &m.skin_vao);
  glDeleteVertexArrays(1, &m.line_vao);
  glDeleteVertexArrays(1, &m.empty_vao);
  glDeleteProgram(m.skin_program);
  glDeleteProgram(m.line_program);
  glDeleteProgram(m.background_program);
}

void Renderer::SetTexture(const Image& texture) {
  glBindTexture(GL_TEXTURE_2D, impl_->texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const GLenum format = texture.channels == 4 ? GL_RGBA : GL_RGB;
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, texture.width, texture.height, 0, format,
               GL_UNSIGNED_BYTE, texture.pixels.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

void Renderer::Draw(const Frame& frame, const Camera& camera, const DrawOptions& options, int width,
                    int height) {
  Impl& m = *impl_;
  if (frame.fish.empty()) return;
  const double L = frame.fish.front().model->body_length;
  glViewport(0, 0, width, height);
  glClearColor(kFog[0], kFog[1], kFog[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  m.DrawBackground();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  m.SetCamera(camera, static_cast<double>(width) / height, L);
  if (options.floor) m.DrawFloor(camera, frame.floor_y, L);
  if (options.trail) m.DrawTrails(frame);
  if (options.skin) m.DrawSkins(frame, options);
  if (options.nodes) m.DrawOverlay(frame, height);
  glBindVertexArray(0);
}

sim::Result<std::unique_ptr<OffscreenTarget>> OffscreenTarget::Create(int width, int height,
                                                                      int samples) {
  std::unique_ptr<OffscreenTarget> t(new OffscreenTarget());
  t->width_ = width;
  t->height_ = height;
  t->samples_ = samples > 1 ? samples : 0;
  auto make = [&](GLuint* fbo, GLuint* color, GLuint* depth, int s) {
    glGenFramebuffers(1, fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, *fbo);
    glGenRenderbuffers(1, color);
    glBindRenderbuffer(GL_RENDERBUFFER, *color);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, *color);
    if (depth != nullptr) {
      glGenRenderbuffers(1, depth);
      glBindRenderbuffer(GL_RENDERBUFFER, *depth);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_DEPTH_COMPONENT24, width, height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, *depth);
    }
    return glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  };
  if (!make(&t->fbo_, &t->color_, &t->depth_, t->samples_))
    return sim::Error{"GL: cannot create a " + std::to_string(width) + "x" +
                      std::to_string(height) + " framebuffer with " + std::to_string(samples) +
                      " samples"};
  if (t->samples_ > 0 && !make(&t->resolve_fbo_, &t->resolve_color_, nullptr, 0))
    return sim::Error{"GL: cannot create the resolve framebuffer"};
  return t;
}

OffscreenTarget::~OffscreenTarget() {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  for (GLuint rb : {color_, depth_, resolve_color_})
    if (rb != 0) glDeleteRenderbuffers(1, &rb);
  for (GLuint fb : {fbo_, resolve_fbo_})
    if (fb != 0) glDeleteFramebuffers(1, &fb);
}

void OffscreenTarget::Bind() { glBindFramebuffer(GL_FRAMEBUFFER, fbo_); }

void OffscreenTarget::ReadRgbBottomUp(std::vector<std::uint8_t>* out) { Read(GL_RGB, 3, out); }

void OffscreenTarget::ReadBgraBottomUp(std::vector<std::uint8_t>* out) { Read(GL_BGRA, 4, out); }

void OffscreenTarget::Read(unsigned format, int bytes_per_pixel, std::vector<std::uint8_t>* out) {
  GLuint read = fbo_;
  if (samples_ > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    read = resolve_fbo_;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, read);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  out->resize(static_cast<size_t>(width_) * static_cast<size_t>(height_) *
              static_cast<size_t>(bytes_per_pixel));
  glReadPixels(0, 0, width_, height_, format, GL_UNSIGNED_BYTE, out->data());
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
}

Image OffscreenTarget::ReadImage() {
  std::vector<std::uint8_t> raw;
  ReadRgbBottomUp(&raw);
  return FromBottomUpRgb(raw, width_, height_);
}

}  // namespace fish::render::gl
