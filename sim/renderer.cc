#include "ooe/sim/renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>

#include "ooe/common/status.h"

namespace ooe::sim {
namespace {

constexpr double kFarOverRange = 1.05;  // GL far plane at least a bit beyond the depth range.
constexpr double kAlmostFar = 1.0 - 1.0 / (1 << 23);  // Largest float window depth below 1.

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_pos_W;
layout(location = 1) in vec3 a_normal_W;
uniform mat4 u_clip_from_W;
out vec3 v_pos_W;
out vec3 v_normal_W;
void main() {
  v_pos_W = a_pos_W;
  v_normal_W = a_normal_W;
  gl_Position = u_clip_from_W * vec4(a_pos_W, 1.0);
}
)";

// Lambert with a fixed directional light plus ambient; flat (face) normals from screen-space
// derivatives when the mesh has no vertex normals. The normal is turned towards the camera so
// meshes with inconsistent normals still shade; culling has already removed back faces.
const char* kFragmentShader = R"(#version 330 core
in vec3 v_pos_W;
in vec3 v_normal_W;
uniform vec3 u_color;
uniform uint u_id;
uniform vec3 u_light_W;
uniform vec3 u_cam_W;
uniform float u_ambient;
uniform int u_vertex_normals;
layout(location = 0) out vec4 o_color;
layout(location = 1) out uint o_id;
void main() {
  vec3 n = u_vertex_normals != 0 ? v_normal_W : cross(dFdx(v_pos_W), dFdy(v_pos_W));
  float len = length(n);
  n = len > 0.0 ? n / len : vec3(0.0, 0.0, 1.0);
  if (dot(n, u_cam_W - v_pos_W) < 0.0) n = -n;
  float shade = u_ambient + (1.0 - u_ambient) * max(dot(n, u_light_W), 0.0);
  o_color = vec4(u_color * shade, 1.0);
  o_id = u_id;
}
)";

// Instance ids only (no RGB requested): no shading, no colour attachment written.
const char* kIdVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_pos_W;
uniform mat4 u_clip_from_W;
void main() { gl_Position = u_clip_from_W * vec4(a_pos_W, 1.0); }
)";
const char* kIdFragmentShader = R"(#version 330 core
uniform uint u_id;
layout(location = 1) out uint o_id;
void main() { o_id = u_id; }
)";

std::mutex g_threads_mutex;
int g_threads_in_use = -1;  // LP_NUM_THREADS fixed by the process's first context.

void setLlvmpipeEnvironmentOnce(int threads) {
  std::lock_guard<std::mutex> lock(g_threads_mutex);
  if (g_threads_in_use >= 0) {
    if (threads != g_threads_in_use)
      std::fprintf(stderr,
                   "ooe renderer: llvmpipe_threads %d ignored; this process runs llvmpipe with %d "
                   "(LP_NUM_THREADS is read once)\n",
                   threads, g_threads_in_use);
    return;
  }
  const std::string value = std::to_string(threads);
  setenv("LP_NUM_THREADS", value.c_str(), 1);
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);  // Not softpipe; keep a user's explicit choice.
  g_threads_in_use = threads;
}

AlignedBox boundsOf(const TriangleMesh& mesh) {
  AlignedBox box;
  if (mesh.vertices.empty()) return box;
  Eigen::Vector3f lo = mesh.vertices[0], hi = mesh.vertices[0];
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  box.min = lo.cast<double>();
  box.max = hi.cast<double>();
  return box;
}

// True unless all 8 corners lie outside one clip plane (conservative frustum test).
bool boxMayBeVisible(const Eigen::Matrix4d& clip_from_W, const AlignedBox& box) {
  std::array<Eigen::Vector4d, 8> c;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector4d p = box.corner(i).homogeneous();
    c[i] = clip_from_W * p;
  }
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      bool all_out = true;
      for (const auto& q : c) {
        if (sign * q[axis] <= q[3]) {  // Inside this plane: -w <= x, x <= w.
          all_out = false;
          break;
        }
      }
      if (all_out) return false;
    }
  }
  return true;
}

// True when every corner of box lies at camera depth z > min_z_m (the box does not reach the near
// plane, so its rasterised faces cover everything inside it).
bool boxInFrontOf(const Eigen::Matrix4d& T_C_W, const AlignedBox& box, double min_z_m) {
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector4d p = box.corner(i).homogeneous();
    if (!(T_C_W.row(2).dot(p) > min_z_m)) return false;
  }
  return true;
}

// The world split into square columns of side cell_m (by triangle centroid, in x and y), each
// drawn and culled on its own: a frame draws the columns its frustum reaches, not the whole world.
std::vector<SceneMesh> chunksOf(const SceneMesh& m, double cell_m) {
  std::vector<std::pair<int64_t, int>> keyed;  // (column key, triangle), sorted for determinism.
  keyed.reserve(m.mesh_W.triangles.size());
  for (int t = 0; t < static_cast<int>(m.mesh_W.triangles.size()); ++t) {
    const Eigen::Vector3i& tri = m.mesh_W.triangles[t];
    Eigen::Vector3f c = Eigen::Vector3f::Zero();
    for (int k = 0; k < 3; ++k) {
      if (tri[k] < 0 || tri[k] >= static_cast<int>(m.mesh_W.vertices.size())) return {m};
      c += m.mesh_W.vertices[tri[k]] / 3.0f;
    }
    const int64_t cx = static_cast<int64_t>(std::floor(c.x() / cell_m));
    const int64_t cy = static_cast<int64_t>(std::floor(c.y() / cell_m));
    keyed.emplace_back(((cx + (1 << 20)) << 21) | (cy + (1 << 20)), t);
  }
  std::stable_sort(keyed.begin(), keyed.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  const bool normals = m.mesh_W.normals.size() == m.mesh_W.vertices.size();
  std::vector<SceneMesh> out;
  std::vector<int> remap(m.mesh_W.vertices.size(), -1);
  for (size_t i = 0; i < keyed.size();) {
    SceneMesh chunk;
    chunk.instance_id = m.instance_id;
    chunk.color = m.color;
    std::vector<int> used;
    size_t j = i;
    for (; j < keyed.size() && keyed[j].first == keyed[i].first; ++j) {
      const Eigen::Vector3i& tri = m.mesh_W.triangles[keyed[j].second];
      Eigen::Vector3i local;
      for (int k = 0; k < 3; ++k) {
        if (remap[tri[k]] < 0) {
          remap[tri[k]] = static_cast<int>(chunk.mesh_W.vertices.size());
          chunk.mesh_W.vertices.push_back(m.mesh_W.vertices[tri[k]]);
          if (normals) chunk.mesh_W.normals.push_back(m.mesh_W.normals[tri[k]]);
          used.push_back(tri[k]);
        }
        local[k] = remap[tri[k]];
      }
      chunk.mesh_W.triangles.push_back(local);
    }
    for (int v : used) remap[v] = -1;
    out.push_back(std::move(chunk));
    i = j;
  }
  return out;
}

GLuint compileShader(GLenum type, const char* source);

GLuint linkProgram(const char* vertex_source, const char* fragment_source, bool with_color) {
  const GLuint vs = compileShader(GL_VERTEX_SHADER, vertex_source);
  const GLuint fs = compileShader(GL_FRAGMENT_SHADER, fragment_source);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  if (with_color) glBindFragDataLocation(program, 0, "o_color");
  glBindFragDataLocation(program, 1, "o_id");
  glLinkProgram(program);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("renderer: shader link failed");
  glDeleteShader(vs);
  glDeleteShader(fs);
  return program;
}

GLuint compileShader(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetShaderInfoLog(shader, sizeof(log) - 1, nullptr, log);
    throw std::runtime_error(std::string("renderer: shader compile failed: ") + log);
  }
  return shader;
}

struct GpuMesh {
  GLuint vao = 0, vbo_pos = 0, vbo_normal = 0, ibo = 0;
  GLuint box_vao = 0, box_vbo = 0, box_ibo = 0, query = 0;  // Objects: occlusion-query box.
  AlignedBox query_box_W;                                   // bounds_W inflated by 1 cm.
  GLsizei index_count = 0;
  bool vertex_normals = false;
  AlignedBox bounds_W;
  uint16_t instance_id = 0;
  Eigen::Vector3f color = Eigen::Vector3f::Zero();
};

}  // namespace

struct Renderer::Impl {
  CameraConfig camera_config;
  RendererConfig config;
  PinholeCamera camera;
  OSMesaContext ctx = nullptr;
  std::vector<uint8_t> osmesa_buffer;  // OSMesa's default framebuffer (unused, required to bind).
  GLuint fbo = 0, rb_color = 0, rb_id = 0, rb_depth = 0, program = 0, id_program = 0;
  GLint u_clip_from_W = -1, u_color = -1, u_id = -1, u_light_W = -1, u_cam_W = -1, u_ambient = -1,
        u_vertex_normals = -1;
  GLint id_u_clip_from_W = -1, id_u_id = -1;  // Uniforms of id_program.
  int draw_rgb = -1;  // Draw buffers set for RGB (1) or ids only (0); -1 not yet set.
  std::vector<GpuMesh> meshes;
  RenderStats stats;
  double near_m = 0.1, far_m = 4.2;  // far_m: this frame's far plane (farPlane()).
  AlignedBox scene_bounds_W;         // Union of every mesh's bounds.
  bool has_scene_bounds = false;
  // Read-back staging (bottom-up rows, as GL returns them).
  std::vector<uint8_t> rgba;
  std::vector<uint16_t> ids;
  std::vector<float> depth;

  void makeCurrent() {
    if (OSMesaGetCurrentContext() == ctx) return;
    if (!OSMesaMakeCurrent(ctx, osmesa_buffer.data(), GL_UNSIGNED_BYTE, camera.width(),
                           camera.height()))
      throw std::runtime_error("renderer: OSMesaMakeCurrent failed");
  }

  // The far plane of a frame taken from cam_W: camera.visible_range_m, or (0, the default) just
  // beyond the scene corner farthest from the camera, so colour and ids reach the end of the world;
  // never nearer than the depth range. A float depth buffer keeps depth exact for any ratio f / n:
  // the relative error of z recovered from d grows with z / n, not with f.
  double farPlane(const Eigen::Vector3d& cam_W) const {
    const double depth_far = camera.rangeM() * kFarOverRange;
    if (camera_config.visible_range_m > 0)
      return std::max(depth_far, camera_config.visible_range_m);
    double farthest = 0.0;
    if (has_scene_bounds)
      for (int i = 0; i < 8; ++i)
        farthest = std::max(farthest, (scene_bounds_W.corner(i) - cam_W).norm());
    return std::max(depth_far, 1.01 * farthest + near_m);
  }

  // clip = P * T_C_W * p_W. P maps the optical frame (x right, y down, z forward) straight to GL
  // clip space: x_win = fx x/z + cx = u, y_win = H - (fy y/z + cy) = H - v (GL rows go up),
  // w = z, and window depth d = f/(f-n) (1 - n/z).
  Eigen::Matrix4d projection(double f) const {
    const double W = camera.width(), H = camera.height(), n = near_m;
    Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
    P(0, 0) = 2.0 * camera.fx() / W;
    P(0, 2) = 2.0 * camera.cx() / W - 1.0;
    P(1, 1) = -2.0 * camera.fy() / H;
    P(1, 2) = 1.0 - 2.0 * camera.cy() / H;
    P(2, 2) = (f + n) / (f - n);
    P(2, 3) = -2.0 * f * n / (f - n);
    P(3, 2) = 1.0;
    return P;
  }

  // The 8 corners and 12 triangles of the object's inflated bounds (both windings drawn: culling
  // is off while querying).
  void uploadQueryBox(GpuMesh* g) {
    const Eigen::Vector3d pad = Eigen::Vector3d::Constant(0.01);
    g->query_box_W.min = g->bounds_W.min - pad;
    g->query_box_W.max = g->bounds_W.max + pad;
    std::array<Eigen::Vector3f, 8> corners;
    for (int i = 0; i < 8; ++i) corners[i] = g->query_box_W.corner(i).cast<float>();
    const GLuint idx[36] = {0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1,
                            2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3};
    glGenVertexArrays(1, &g->box_vao);
    glBindVertexArray(g->box_vao);
    glGenBuffers(1, &g->box_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g->box_vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof(corners), corners.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector3f), nullptr);
    glDisableVertexAttribArray(1);
    glVertexAttrib3f(1, 0.f, 0.f, 1.f);
    glGenBuffers(1, &g->box_ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g->box_ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof(idx), idx, GL_STATIC_DRAW);
    glBindVertexArray(0);
    glGenQueries(1, &g->query);
  }

  // True when some fragment of g's query box passes the depth test (nothing is written). With
  // behind_everything the box is tested at the far end of the depth range: visible where nothing
  // at all was drawn.
  bool queryBoxVisible(const GpuMesh& g, bool behind_everything = false) {
    if (behind_everything) glDepthRange(kAlmostFar, kAlmostFar);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glDisable(GL_CULL_FACE);
    glBeginQuery(GL_ANY_SAMPLES_PASSED, g.query);
    glBindVertexArray(g.box_vao);
    glDrawElements(GL_TRIANGLES, 36, GL_UNSIGNED_INT, nullptr);
    glEndQuery(GL_ANY_SAMPLES_PASSED);
    if (behind_everything) glDepthRange(0.0, 1.0);
    glEnable(GL_CULL_FACE);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    GLuint any = 1;
    glGetQueryObjectuiv(g.query, GL_QUERY_RESULT, &any);
    return any != 0;
  }

  void upload(const SceneMesh& m) {
    GpuMesh g;
    g.instance_id = m.instance_id;
    g.color = Eigen::Vector3f(m.color.r, m.color.g, m.color.b) / 255.0f;
    g.bounds_W = boundsOf(m.mesh_W);
    g.index_count = static_cast<GLsizei>(m.mesh_W.triangles.size() * 3);
    g.vertex_normals =
        !m.mesh_W.normals.empty() && m.mesh_W.normals.size() == m.mesh_W.vertices.size();
    for (const auto& t : m.mesh_W.triangles) {
      if (t.minCoeff() < 0 || t.maxCoeff() >= static_cast<int>(m.mesh_W.vertices.size()))
        throw InputError("renderer: mesh with instance id " + std::to_string(m.instance_id) +
                         " has a triangle index out of range");
    }
    if (g.index_count == 0) {
      meshes.push_back(g);
      return;
    }
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    glGenBuffers(1, &g.vbo_pos);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo_pos);
    glBufferData(GL_ARRAY_BUFFER, m.mesh_W.vertices.size() * sizeof(float) * 3,
                 m.mesh_W.vertices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector3f), nullptr);
    if (g.vertex_normals) {
      glGenBuffers(1, &g.vbo_normal);
      glBindBuffer(GL_ARRAY_BUFFER, g.vbo_normal);
      glBufferData(GL_ARRAY_BUFFER, m.mesh_W.normals.size() * sizeof(float) * 3,
                   m.mesh_W.normals.data(), GL_STATIC_DRAW);
      glEnableVertexAttribArray(1);
      glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector3f), nullptr);
    } else {
      glDisableVertexAttribArray(1);
      glVertexAttrib3f(1, 0.f, 0.f, 1.f);
    }
    glGenBuffers(1, &g.ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
    static_assert(sizeof(Eigen::Vector3i) == 3 * sizeof(GLuint));
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, m.mesh_W.triangles.size() * sizeof(Eigen::Vector3i),
                 m.mesh_W.triangles.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    if (m.instance_id != kInstanceWorld) uploadQueryBox(&g);
    meshes.push_back(g);
  }
};

Renderer::Renderer(const Scene& scene, const CameraConfig& camera, const RendererConfig& config)
    : impl_(std::make_unique<Impl>()) {
  std::string why;
  if (!camera.isValid(&why)) throw InputError("renderer: camera." + why);
  if (!config.isValid(&why)) throw InputError("renderer: renderer." + why);
  Impl& I = *impl_;
  I.camera_config = camera;
  I.config = config;
  I.camera = PinholeCamera::fromConfig(camera);
  I.near_m = camera.near_m;
  I.far_m = camera.range_m * kFarOverRange;
  for (const auto& m : scene.meshes) {
    if (m.mesh_W.vertices.empty()) continue;
    const AlignedBox b = boundsOf(m.mesh_W);
    if (!I.has_scene_bounds) {
      I.scene_bounds_W = b;
      I.has_scene_bounds = true;
    } else {
      I.scene_bounds_W.min = I.scene_bounds_W.min.cwiseMin(b.min);
      I.scene_bounds_W.max = I.scene_bounds_W.max.cwiseMax(b.max);
    }
  }
  setLlvmpipeEnvironmentOnce(config.llvmpipe_threads);

  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  I.ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (I.ctx == nullptr)
    throw std::runtime_error("renderer: OSMesaCreateContextAttribs (GL 3.3 core) failed");
  I.osmesa_buffer.assign(static_cast<size_t>(camera.width_px) * camera.height_px * 4, 0);
  I.makeCurrent();

  I.program = linkProgram(kVertexShader, kFragmentShader, true);
  I.id_program = linkProgram(kIdVertexShader, kIdFragmentShader, false);
  I.id_u_clip_from_W = glGetUniformLocation(I.id_program, "u_clip_from_W");
  I.id_u_id = glGetUniformLocation(I.id_program, "u_id");
  I.u_clip_from_W = glGetUniformLocation(I.program, "u_clip_from_W");
  I.u_color = glGetUniformLocation(I.program, "u_color");
  I.u_id = glGetUniformLocation(I.program, "u_id");
  I.u_light_W = glGetUniformLocation(I.program, "u_light_W");
  I.u_cam_W = glGetUniformLocation(I.program, "u_cam_W");
  I.u_ambient = glGetUniformLocation(I.program, "u_ambient");
  I.u_vertex_normals = glGetUniformLocation(I.program, "u_vertex_normals");

  const int W = camera.width_px, H = camera.height_px;
  glGenFramebuffers(1, &I.fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, I.fbo);
  glGenRenderbuffers(1, &I.rb_color);
  glBindRenderbuffer(GL_RENDERBUFFER, I.rb_color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, W, H);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, I.rb_color);
  glGenRenderbuffers(1, &I.rb_id);
  glBindRenderbuffer(GL_RENDERBUFFER, I.rb_id);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_R16UI, W, H);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, I.rb_id);
  glGenRenderbuffers(1, &I.rb_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, I.rb_depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, W, H);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, I.rb_depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("renderer: off-screen framebuffer incomplete");

  glViewport(0, 0, W, H);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glDisable(GL_DITHER);
  glDisable(GL_BLEND);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);

  glUseProgram(I.program);
  // Fixed sun: from above, slightly ahead and to the side, so walls of different orientation
  // differ.
  const Eigen::Vector3f light_W = Eigen::Vector3f(0.35f, 0.55f, 0.75f).normalized();
  glUniform3f(I.u_light_W, light_W.x(), light_W.y(), light_W.z());
  glUniform1f(I.u_ambient, static_cast<float>(config.ambient));

  for (const auto& m : scene.meshes) {
    if (config.object_lod_cell_m > 0 && m.instance_id != kInstanceWorld) {
      SceneMesh lod = m;
      lod.mesh_W = clusterVertices(m.mesh_W, config.object_lod_cell_m);
      I.upload(lod);
    } else if (m.instance_id == kInstanceWorld && config.world_chunk_m > 0) {
      for (const SceneMesh& chunk : chunksOf(m, config.world_chunk_m)) I.upload(chunk);
    } else {
      I.upload(m);
    }
  }
  if (glGetError() != GL_NO_ERROR) throw std::runtime_error("renderer: GL error during setup");
  I.rgba.resize(static_cast<size_t>(W) * H * 4);
  I.ids.resize(static_cast<size_t>(W) * H);
  I.depth.resize(static_cast<size_t>(W) * H);
}

Renderer::~Renderer() {
  if (impl_ == nullptr || impl_->ctx == nullptr) return;
  Impl& I = *impl_;
  if (OSMesaMakeCurrent(I.ctx, I.osmesa_buffer.data(), GL_UNSIGNED_BYTE, I.camera.width(),
                        I.camera.height())) {
    for (auto& g : I.meshes) {
      if (g.vao == 0) continue;
      glDeleteBuffers(1, &g.vbo_pos);
      if (g.vbo_normal) glDeleteBuffers(1, &g.vbo_normal);
      glDeleteBuffers(1, &g.ibo);
      glDeleteVertexArrays(1, &g.vao);
      if (g.box_vao) {
        glDeleteBuffers(1, &g.box_vbo);
        glDeleteBuffers(1, &g.box_ibo);
        glDeleteVertexArrays(1, &g.box_vao);
        glDeleteQueries(1, &g.query);
      }
    }
    glDeleteRenderbuffers(1, &I.rb_color);
    glDeleteRenderbuffers(1, &I.rb_id);
    glDeleteRenderbuffers(1, &I.rb_depth);
    glDeleteFramebuffers(1, &I.fbo);
    glDeleteProgram(I.program);
    glDeleteProgram(I.id_program);
  }
  OSMesaDestroyContext(I.ctx);
}

Frame Renderer::render(const Transformation& T_W_C, RenderChannels channels) {
  Frame frame;
  render(T_W_C, &frame, channels);
  return frame;
}

void Renderer::render(const Transformation& T_W_C, Frame* frame, RenderChannels channels) {
  Impl& I = *impl_;
  I.makeCurrent();
  const int W = I.camera.width(), H = I.camera.height();
  const Eigen::Vector3d cam_W = T_W_C.translation();
  const bool rgb = channels.rgb;
  // distant_world = false (ids only): a near pass with the far plane at the depth range (what ooe
  // rendered before colour and ids saw farther than depth), then the image rectangle of every
  // distant object that the near pass does not hide drawn again out to the full far plane.
  const double full_far = I.farPlane(cam_W);
  const double depth_far = I.camera.rangeM() * kFarOverRange;
  const bool split = !rgb && !channels.distant_world && full_far > depth_far;
  I.far_m = split ? depth_far : full_far;
  const Eigen::Matrix4d T_C_W = T_W_C.inverse().matrix();
  const Eigen::Matrix4d clip_from_W = I.projection(I.far_m) * T_C_W;
  const Eigen::Matrix4f clip_from_W_f = clip_from_W.cast<float>();

  glBindFramebuffer(GL_FRAMEBUFFER, I.fbo);
  // Without RGB the colour attachment is neither cleared, shaded nor read back.
  if (I.draw_rgb != static_cast<int>(rgb)) {
    const GLenum draw_buffers[] = {static_cast<GLenum>(rgb ? GL_COLOR_ATTACHMENT0 : GL_NONE),
                                   GL_COLOR_ATTACHMENT1};
    glDrawBuffers(2, draw_buffers);
    I.draw_rgb = rgb;
  }
  const GLfloat clear_color[4] = {0.f, 0.f, 0.f, 1.f};
  const GLuint clear_id[4] = {0, 0, 0, 0};
  if (rgb) glClearBufferfv(GL_COLOR, 0, clear_color);
  glClearBufferuiv(GL_COLOR, 1, clear_id);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  GLint u_id = I.id_u_id;
  if (rgb) {
    glUseProgram(I.program);
    glUniformMatrix4fv(I.u_clip_from_W, 1, GL_FALSE, clip_from_W_f.data());  // Column-major.
    glUniform3f(I.u_cam_W, static_cast<float>(cam_W.x()), static_cast<float>(cam_W.y()),
                static_cast<float>(cam_W.z()));
    u_id = I.u_id;
  } else {
    glUseProgram(I.id_program);
    glUniformMatrix4fv(I.id_u_clip_from_W, 1, GL_FALSE, clip_from_W_f.data());
  }
  I.stats = RenderStats{};
  I.stats.far_plane_m = full_far;
  Eigen::Matrix4d cull_clip = clip_from_W;  // What drawAll culls against (the far pass: its rect).
  const auto drawAll = [&] {
    for (const auto& g : I.meshes) {
      if (g.index_count == 0) continue;
      if (I.config.cull_objects_outside_view && !boxMayBeVisible(cull_clip, g.bounds_W)) continue;
      // Objects come after the world (makeScene order): the depth buffer holds what hides them.
      if (I.config.occlusion_queries && g.query != 0 &&
          boxInFrontOf(T_C_W, g.query_box_W, 1.01 * I.near_m) && !I.queryBoxVisible(g)) {
        ++I.stats.objects_occluded;
        continue;
      }
      if (rgb) {
        glUniform3f(I.u_color, g.color.x(), g.color.y(), g.color.z());
        glUniform1i(I.u_vertex_normals, g.vertex_normals ? 1 : 0);
      }
      glUniform1ui(u_id, g.instance_id);
      glBindVertexArray(g.vao);
      glDrawElements(GL_TRIANGLES, g.index_count, GL_UNSIGNED_INT, nullptr);
      ++I.stats.meshes_drawn;
      I.stats.triangles_drawn += g.index_count / 3;
    }
  };
  drawAll();
  int c0 = 0, c1 = 0, r0 = 0, r1 = 0;  // The far pass's image rectangle (columns, rows).
  Eigen::Matrix4d clip_far = clip_from_W;
  if (split) {
    clip_far = I.projection(full_far) * T_C_W;
    const Eigen::Matrix4f clip_far_f = clip_far.cast<float>();
    glUniformMatrix4fv(I.id_u_clip_from_W, 1, GL_FALSE, clip_far_f.data());
    double u0 = W, v0 = H, u1 = 0, v1 = 0;
    for (const auto& g : I.meshes) {
      if (g.index_count == 0 || g.instance_id == kInstanceWorld) continue;
      if (I.config.cull_objects_outside_view && !boxMayBeVisible(clip_far, g.bounds_W)) continue;
      double z_min = 1e300, z_max = -1e300;
      std::array<Eigen::Vector3d, 8> p_C;
      for (int i = 0; i < 8; ++i) {
        p_C[i] = (T_C_W * g.bounds_W.corner(i).homogeneous()).head<3>();
        z_min = std::min(z_min, p_C[i].z());
        z_max = std::max(z_max, p_C[i].z());
      }
      if (z_max <= depth_far) continue;  // Drawn whole by the near pass.
      if (channels.distant_objects_max_m > 0 && z_min > channels.distant_objects_max_m) continue;
      if (z_min <= 1.01 * I.near_m) {  // Reaches the camera: the whole image.
        u0 = v0 = 0;
        u1 = W;
        v1 = H;
        continue;
      }
      // Wholly beyond the near pass: hidden when everything the near pass drew covers its box.
      if (I.config.occlusion_queries && g.query != 0 && z_min > depth_far &&
          !I.queryBoxVisible(g, /*behind_everything=*/true)) {
        ++I.stats.objects_occluded;
        continue;
      }
      for (const auto& q : p_C) {
        const double u = I.camera.fx() * q.x() / q.z() + I.camera.cx();
        const double v = I.camera.fy() * q.y() / q.z() + I.camera.cy();
        u0 = std::min(u0, u);
        u1 = std::max(u1, u);
        v0 = std::min(v0, v);
        v1 = std::max(v1, v);
      }
    }
    c0 = std::clamp(static_cast<int>(std::floor(u0)) - 1, 0, W);
    c1 = std::clamp(static_cast<int>(std::ceil(u1)) + 1, 0, W);
    r0 = std::clamp(static_cast<int>(std::floor(v0)) - 1, 0, H);
    r1 = std::clamp(static_cast<int>(std::ceil(v1)) + 1, 0, H);
    if (c1 > c0 && r1 > r0) {
      glEnable(GL_SCISSOR_TEST);
      glScissor(c0, H - r1, c1 - c0, r1 - r0);  // GL rows run bottom-up.
      glClearBufferuiv(GL_COLOR, 1, clear_id);
      glClear(GL_DEPTH_BUFFER_BIT);
      // Cull against the rectangle's own frustum: its NDC range stretched to [-1, 1].
      const double a0 = 2.0 * c0 / W - 1, a1 = 2.0 * c1 / W - 1;
      const double b0 = 2.0 * (H - r1) / H - 1, b1 = 2.0 * (H - r0) / H - 1;
      Eigen::Matrix4d S = Eigen::Matrix4d::Identity();  // x' = s x + t w on clip coordinates.
      S(0, 0) = 2.0 / (a1 - a0);
      S(0, 3) = -(a1 + a0) / (a1 - a0);
      S(1, 1) = 2.0 / (b1 - b0);
      S(1, 3) = -(b1 + b0) / (b1 - b0);
      cull_clip = S * clip_far;
      drawAll();
      glDisable(GL_SCISSOR_TEST);
      I.stats.far_pass_pixels = (c1 - c0) * (r1 - r0);
    } else {
      c0 = c1 = r0 = r1 = 0;
    }
  }
  glBindVertexArray(0);

  if (rgb) {
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, I.rgba.data());
  }
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  if (channels.instance_ids)
    glReadPixels(0, 0, W, H, GL_RED_INTEGER, GL_UNSIGNED_SHORT, I.ids.data());
  glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, I.depth.data());
  const GLenum err = glGetError();
  if (err != GL_NO_ERROR)
    throw std::runtime_error("renderer: GL error " + std::to_string(err) + " in render()");

  if (!rgb) {
    frame->rgb = RgbImage();
  } else if (frame->rgb.width() != W || frame->rgb.height() != H) {
    frame->rgb = RgbImage(W, H);
  }
  if (!channels.instance_ids) {
    frame->instance_ids = InstanceImage();
  } else if (frame->instance_ids.width() != W || frame->instance_ids.height() != H) {
    frame->instance_ids = InstanceImage(W, H);
  }
  if (frame->depth_m.width() != W || frame->depth_m.height() != H)
    frame->depth_m = DepthImage(W, H);
  // z = n f / (f - d (f - n)) inverts d = f/(f-n) (1 - n/z). In float: f - d (f - n) loses at
  // most ~5e-6 relative at the far end (d within 2^-24), i.e. < 0.1 mm at 4 m. One plain loop per
  // channel (rows flipped: GL rows run bottom-up) so that each vectorises.
  const float n = static_cast<float>(I.near_m), f = static_cast<float>(I.far_m);
  const float range = static_cast<float>(I.camera.rangeM());
  const float nf = n * f, fmn = f - n;
  // Four pixels at a time with GCC/Clang vector extensions (portable across targets): neither
  // GCC's -O2 cost model nor Eigen 3.4's select() vectorised this loop, 5 % of a trial.
  using V4 = float __attribute__((vector_size(16)));
  const V4 v_one = {1.f, 1.f, 1.f, 1.f}, v_dmax = v_one * 0.999999f, v_zero = v_one * 0.f;
  for (int row = 0; row < H; ++row) {
    const float* src_d = I.depth.data() + static_cast<size_t>(H - 1 - row) * W;
    float* dst_d = frame->depth_m.data() + static_cast<size_t>(row) * W;
    int col = 0;
    for (; col + 4 <= W; col += 4) {
      V4 d;
      std::memcpy(&d, src_d + col, sizeof(d));
      const V4 zm = nf / (f - (d < v_dmax ? d : v_dmax) * fmn);
      const V4 z = ((d < v_one) & (zm <= range) & (zm >= n)) ? zm : v_zero;
      std::memcpy(dst_d + col, &z, sizeof(z));
    }
    for (; col < W; ++col) {
      const float d = src_d[col];
      const float zm = nf / (f - std::min(d, 0.999999f) * fmn);
      dst_d[col] = (d < 1.f && zm <= range && zm >= n) ? zm : 0.f;
    }
  }
  // The far pass's rectangle holds depth of the full far plane.
  if (c1 > c0) {
    const float ff = static_cast<float>(full_far), nff = n * ff, ffmn = ff - n;
    for (int row = r0; row < r1; ++row) {
      const float* src_d = I.depth.data() + static_cast<size_t>(H - 1 - row) * W;
      float* dst_d = frame->depth_m.data() + static_cast<size_t>(row) * W;
      for (int col = c0; col < c1; ++col) {
        const float d = src_d[col];
        const float zm = nff / (ff - std::min(d, 0.999999f) * ffmn);
        dst_d[col] = (d < 1.f && zm <= range && zm >= n) ? zm : 0.f;
      }
    }
  }
  if (channels.instance_ids) {
    for (int row = 0; row < H; ++row) {
      std::memcpy(frame->instance_ids.data() + static_cast<size_t>(row) * W,
                  I.ids.data() + static_cast<size_t>(H - 1 - row) * W, sizeof(uint16_t) * W);
    }
  }
  if (rgb) {
    for (int row = 0; row < H; ++row) {
      const uint8_t* src = I.rgba.data() + static_cast<size_t>(H - 1 - row) * W * 4;
      uint8_t* dst = reinterpret_cast<uint8_t*>(frame->rgb.data() + static_cast<size_t>(row) * W);
      for (int col = 0; col < W; ++col) {
        dst[3 * col] = src[4 * col];
        dst[3 * col + 1] = src[4 * col + 1];
        dst[3 * col + 2] = src[4 * col + 2];
      }
    }
  }
  frame->T_W_C = T_W_C;
  frame->camera = I.camera;
}

const PinholeCamera& Renderer::camera() const { return impl_->camera; }
const RenderStats& Renderer::lastStats() const { return impl_->stats; }

int Renderer::llvmpipeThreadsInUse() {
  std::lock_guard<std::mutex> lock(g_threads_mutex);
  return g_threads_in_use;
}

Scene makeScene(const TriangleMesh& world_W, Rgb8 world_color,
                const std::vector<std::pair<TriangleMesh, Rgb8>>& objects_W) {
  Scene scene;
  scene.meshes.push_back({world_W, kInstanceWorld, world_color});
  for (size_t k = 0; k < objects_W.size(); ++k)
    scene.meshes.push_back(
        {objects_W[k].first, instanceIdOfObject(static_cast<int>(k)), objects_W[k].second});
  return scene;
}

}  // namespace ooe::sim
