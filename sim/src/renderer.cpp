#include "servotree/sim/renderer.hpp"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cmath>
#include <map>
#include <string>

#include "image_noise.hpp"
#include "mesh_builder.hpp"
#include "servotree/sim/rng.hpp"
#include "servotree/sim/world.hpp"

namespace servotree::sim {
namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;      // part -> base
uniform mat4 u_view;       // base -> camera optical frame (x right, y down, z forward)
uniform mat4 u_projection; // optical frame -> clip, rows flipped so row 0 reads back first
out vec3 v_normal_base;
out vec3 v_local;
out float v_depth;
void main() {
  vec4 p_base = u_model * vec4(a_position, 1.0);
  vec4 p_cam = u_view * p_base;
  v_normal_base = mat3(u_model) * a_normal;
  v_local = a_position;
  v_depth = p_cam.z;
  gl_Position = u_projection * p_cam;
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec3 v_normal_base;
in vec3 v_local;
in float v_depth;
uniform vec3 u_color;
uniform int u_texture;        // 0 plain, 1 checker, 2 noise
uniform float u_texture_scale;
uniform float u_texture_contrast;
uniform uint u_object_id;
uniform int u_light_count;
uniform vec3 u_light_dir[4];
uniform vec3 u_light_color[4];
uniform float u_ambient;
layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_depth;
layout(location = 2) out uint o_id;
uniform sampler2D u_noise;  // tileable value noise, precomputed (cheap on a CPU rasteriser)
void main() {
  vec3 albedo = u_color;
  vec3 q = v_local / u_texture_scale;
  if (u_texture == 1) {
    float c = mod(floor(q.x) + floor(q.y) + floor(q.z), 2.0);
    albedo *= 1.0 - u_texture_contrast + 2.0 * u_texture_contrast * c;
  } else if (u_texture == 2) {
    float n = texture(u_noise, (q.xy + q.z * vec2(0.37, 0.61)) / 8.0).r;
    albedo *= 1.0 - u_texture_contrast + 2.0 * u_texture_contrast * n;
  }
  vec3 n = normalize(v_normal_base);
  vec3 light = vec3(u_ambient);
  for (int i = 0; i < u_light_count; ++i) light += u_light_color[i] * max(dot(n, -u_light_dir[i]), 0.0);
  o_color = vec4(clamp(albedo * light, 0.0, 1.0), 1.0);
  o_depth = v_depth;
  o_id = u_object_id;
}
)";

GLuint compile(GLenum type, const char* source) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw RenderError(std::string("renderer: shader compilation failed: ") + log);
  }
  return s;
}

Eigen::Matrix4f toGl(const Eigen::Isometry3d& T) { return T.matrix().cast<float>(); }

struct Target {
  GLuint fbo = 0, color = 0, depth_tex = 0, id_tex = 0, depth_rb = 0;
  int width = 0, height = 0;
};

}  // namespace

robot::CameraIntrinsics d435Intrinsics(int w, int h, double fx_per_width) {
  robot::CameraIntrinsics k;
  k.width = w;
  k.height = h;
  k.fx = k.fy = fx_per_width * w;
  k.cx = (w - 1) / 2.0;
  k.cy = (h - 1) / 2.0;
  return k;
}

struct Renderer::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  GLuint program = 0, vao = 0, vbo = 0, noise_tex = 0;
  struct Part {
    GLint first = 0;
    GLsizei count = 0;
  };
  std::vector<Part> parts;
  std::map<std::pair<int, int>, Target> targets;
  RenderOptions options;
  GLint u_model = -1, u_view, u_projection, u_color, u_texture, u_texture_scale, u_texture_contrast, u_object_id,
        u_light_count, u_light_dir, u_light_color, u_ambient, u_noise;

  void openDisplay() {
    std::string tried;
    if (epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_device_enumeration") ||
        epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_device_base")) {
      EGLDeviceEXT devices[16];
      EGLint count = 0;
      if (eglQueryDevicesEXT(16, devices, &count) && count > 0) {
        // Prefer a hardware device; Mesa lists its software device last.
        for (EGLint i = 0; i < count && display == EGL_NO_DISPLAY; ++i) {
          EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
          EGLint major = 0, minor = 0;
          if (d != EGL_NO_DISPLAY && eglInitialize(d, &major, &minor)) display = d;
        }
        if (display == EGL_NO_DISPLAY) tried += std::to_string(count) + " EGL device(s) found but none initialised; ";
      } else {
        tried += "no EGL device enumerated; ";
      }
    } else {
      tried += "EGL_EXT_device_enumeration unavailable; ";
    }
    if (display == EGL_NO_DISPLAY && epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless")) {
      EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      EGLint major = 0, minor = 0;
      if (d != EGL_NO_DISPLAY && eglInitialize(d, &major, &minor)) display = d;
      else tried += "Mesa surfaceless platform failed to initialise; ";
    }
    if (display == EGL_NO_DISPLAY)
      throw RenderError("renderer: no EGL device could be opened (" + tried +
                        "install Mesa's EGL (libegl-mesa0, libgl1-mesa-dri) or a GPU driver with EGL)");
  }

  void createContext() {
    if (!eglBindAPI(EGL_OPENGL_API)) throw RenderError("renderer: eglBindAPI(EGL_OPENGL_API) failed");
    const EGLint ctx_attr[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    // No surface: everything renders into framebuffer objects.
    context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, ctx_attr);
    if (context == EGL_NO_CONTEXT) {
      const EGLint cfg_attr[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      EGLConfig config;
      EGLint n = 0;
      if (eglChooseConfig(display, cfg_attr, &config, 1, &n) && n > 0)
        context = eglCreateContext(display, config, EGL_NO_CONTEXT, ctx_attr);
    }
    if (context == EGL_NO_CONTEXT)
      throw RenderError("renderer: cannot create an OpenGL 3.3 core context (EGL error 0x" +
                        std::to_string(eglGetError()) + ")");
    makeCurrent();
  }

  void makeCurrent() {
    if (eglGetCurrentContext() != context && !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
      throw RenderError("renderer: eglMakeCurrent failed");
  }

  void buildProgram() {
    const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
    program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) throw RenderError("renderer: shader program failed to link");
    auto loc = [&](const char* n) { return glGetUniformLocation(program, n); };
    u_model = loc("u_model");
    u_view = loc("u_view");
    u_projection = loc("u_projection");
    u_color = loc("u_color");
    u_texture = loc("u_texture");
    u_texture_scale = loc("u_texture_scale");
    u_texture_contrast = loc("u_texture_contrast");
    u_object_id = loc("u_object_id");
    u_light_count = loc("u_light_count");
    u_light_dir = loc("u_light_dir");
    u_light_color = loc("u_light_color");
    u_ambient = loc("u_ambient");
    u_noise = loc("u_noise");
  }

  // Two octaves of value noise on a 128x128 torus (one texture period = 8 noise cells), fixed seed
  // so every run renders the same textures.
  void buildNoiseTexture() {
    const int n = 128, cells = 8;
    Rng rng(12345);
    std::vector<float> lattice(cells * cells * 4);
    for (auto& v : lattice) v = static_cast<float>(rng.uniform());
    auto value = [&](double x, double y, int period, int offset) {
      const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
      double fx = x - x0, fy = y - y0;
      fx = fx * fx * (3 - 2 * fx);
      fy = fy * fy * (3 - 2 * fy);
      auto at = [&](int i, int j) {
        return lattice[(((j % period) + period) % period * period + ((i % period) + period) % period) + offset];
      };
      return (at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx) * (1 - fy) + (at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx) * fy;
    };
    std::vector<std::uint8_t> pixels(n * n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double u = double(i) / n * cells, v = double(j) / n * cells;
        const double a = value(u, v, cells, 0);
        const double b = value(2 * u, 2 * v, cells, 0);
        pixels[j * n + i] = static_cast<std::uint8_t>(std::lround(255 * (0.65 * a + 0.35 * b)));
      }
    glGenTextures(1, &noise_tex);
    glBindTexture(GL_TEXTURE_2D, noise_tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, n, n, 0, GL_RED, GL_UNSIGNED_BYTE, pixels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  }

  void uploadMeshes(const World& world) {
    std::vector<detail::Vertex> all;
    for (const VisualPart& p : world.visualParts()) {
      const auto mesh = detail::buildMesh(p.mesh);
      parts.push_back({static_cast<GLint>(all.size()), static_cast<GLsizei>(mesh.size())});
      all.insert(all.end(), mesh.begin(), mesh.end());
    }
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, all.size() * sizeof(detail::Vertex), all.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(detail::Vertex), nullptr);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(detail::Vertex),
                          reinterpret_cast<void*>(offsetof(detail::Vertex, normal)));
    glEnableVertexAttribArray(1);
  }

  Target& target(int w, int h) {
    auto it = targets.find({w, h});
    if (it != targets.end()) return it->second;
    Target t;
    t.width = w;
    t.height = h;
    glGenFramebuffers(1, &t.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    auto tex = [&](GLuint& id, GLint internal, GLenum format, GLenum type, GLenum attachment) {
      glGenTextures(1, &id);
      glBindTexture(GL_TEXTURE_2D, id);
      glTexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, format, type, nullptr);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, id, 0);
    };
    tex(t.color, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, GL_COLOR_ATTACHMENT0);
    tex(t.depth_tex, GL_R32F, GL_RED, GL_FLOAT, GL_COLOR_ATTACHMENT1);
    tex(t.id_tex, GL_R16UI, GL_RED_INTEGER, GL_UNSIGNED_SHORT, GL_COLOR_ATTACHMENT2);
    glGenRenderbuffers(1, &t.depth_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, t.depth_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth_rb);
    const GLenum buffers[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
    glDrawBuffers(3, buffers);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("renderer: framebuffer " + std::to_string(w) + "x" + std::to_string(h) + " is incomplete");
    return targets.emplace(std::make_pair(w, h), t).first->second;
  }

  RenderedImages render(const World& world, const CameraView& view, const SceneSpec& scene) {
    const auto& k = view.intrinsics;
    if (k.width <= 0 || k.height <= 0 || k.fx <= 0 || k.fy <= 0)
      throw std::invalid_argument("renderer: camera intrinsics must have positive size and focal lengths");
    if (!(view.near_m > 0 && view.far_m > view.near_m))
      throw std::invalid_argument("renderer: need 0 < near_m < far_m");
    makeCurrent();
    Target& t = target(k.width, k.height);
    glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    glViewport(0, 0, t.width, t.height);
    glEnable(GL_DEPTH_TEST);
    // Meshes are closed with outward counter-clockwise faces; the row flip in the projection
    // mirrors the winding, so front faces are clockwise on screen.
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CW);
    const Eigen::Vector3d bg = options.background.value_or(scene.background);
    const float bg_color[4] = {float(bg.x()), float(bg.y()), float(bg.z()), 1.0f};
    const float zero[4] = {0, 0, 0, 0};
    const GLuint zero_id[4] = {0, 0, 0, 0};
    glClearBufferfv(GL_COLOR, 0, bg_color);
    glClearBufferfv(GL_COLOR, 1, zero);
    glClearBufferuiv(GL_COLOR, 2, zero_id);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);

    // Projection straight from the pinhole model in OpenCV's optical frame. OpenCV pixel
    // centres sit at integer coordinates, GL's at +0.5; GL row 0 is read back first, so
    // mapping v = 0 to NDC y = -1 yields top-first images without a flip.
    const double W = t.width, H = t.height, n = view.near_m, f = view.far_m;
    Eigen::Matrix4f P = Eigen::Matrix4f::Zero();
    P(0, 0) = float(2 * k.fx / W);
    P(0, 2) = float(2 * (k.cx + 0.5) / W - 1);
    P(1, 1) = float(2 * k.fy / H);
    P(1, 2) = float(2 * (k.cy + 0.5) / H - 1);
    P(2, 2) = float((f + n) / (f - n));
    P(2, 3) = float(-2 * f * n / (f - n));
    P(3, 2) = 1;
    const Eigen::Matrix4f V = toGl(view.T_base_cam.inverse());

    glUseProgram(program);
    glBindVertexArray(vao);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, noise_tex);
    glUniform1i(u_noise, 0);
    glUniformMatrix4fv(u_view, 1, GL_FALSE, V.data());
    glUniformMatrix4fv(u_projection, 1, GL_FALSE, P.data());
    const int lights = std::min<int>(4, static_cast<int>(scene.lights.size()));
    float dirs[12], cols[12];
    for (int i = 0; i < lights; ++i) {
      const Eigen::Vector3d d = options.light_direction.value_or(scene.lights[i].direction).normalized();
      const Eigen::Vector3d c = scene.lights[i].color * scene.lights[i].intensity * options.light_intensity_scale;
      for (int j = 0; j < 3; ++j) {
        dirs[3 * i + j] = float(d[j]);
        cols[3 * i + j] = float(c[j]);
      }
    }
    glUniform1i(u_light_count, lights);
    if (lights > 0) {
      glUniform3fv(u_light_dir, lights, dirs);
      glUniform3fv(u_light_color, lights, cols);
    }
    glUniform1f(u_ambient, float(scene.ambient * options.ambient_scale));

    const std::vector<Eigen::Isometry3d> poses = world.bodyPoses();
    const auto& visuals = world.visualParts();
    for (std::size_t i = 0; i < visuals.size(); ++i) {
      const VisualPart& v = visuals[i];
      const Eigen::Matrix4f M = toGl(poses[v.body] * v.T_body_part);
      glUniformMatrix4fv(u_model, 1, GL_FALSE, M.data());
      glUniform3f(u_color, float(v.material.color.x()), float(v.material.color.y()), float(v.material.color.z()));
      glUniform1i(u_texture, static_cast<int>(v.material.texture));
      glUniform1f(u_texture_scale, float(v.material.texture_scale_m));
      glUniform1f(u_texture_contrast, float(v.material.texture_contrast));
      glUniform1ui(u_object_id, static_cast<GLuint>(v.object_id));
      glDrawArrays(GL_TRIANGLES, parts[i].first, parts[i].count);
    }

    RenderedImages out;
    out.rgb.create(t.height, t.width, CV_8UC3);
    out.depth_m.create(t.height, t.width, CV_32FC1);
    out.mask.create(t.height, t.width, CV_16UC1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, t.width, t.height, GL_RGB, GL_UNSIGNED_BYTE, out.rgb.data);
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, t.width, t.height, GL_RED, GL_FLOAT, out.depth_m.data);
    glReadBuffer(GL_COLOR_ATTACHMENT2);
    glReadPixels(0, 0, t.width, t.height, GL_RED_INTEGER, GL_UNSIGNED_SHORT, out.mask.data);
    const GLenum err = glGetError();
    if (err != GL_NO_ERROR) throw RenderError("renderer: OpenGL error 0x" + std::to_string(err) + " while rendering");
    detail::applyImageNoise(out.rgb, out.depth_m, k, view.noise, world.seed(), static_cast<std::uint64_t>(world.stepCount()));
    return out;
  }

  ~Impl() {
    if (context != EGL_NO_CONTEXT) {
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context);
      for (auto& [size, t] : targets) {
        glDeleteFramebuffers(1, &t.fbo);
        glDeleteTextures(1, &t.color);
        glDeleteTextures(1, &t.depth_tex);
        glDeleteTextures(1, &t.id_tex);
        glDeleteRenderbuffers(1, &t.depth_rb);
      }
      glDeleteTextures(1, &noise_tex);
      glDeleteBuffers(1, &vbo);
      glDeleteVertexArrays(1, &vao);
      glDeleteProgram(program);
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(display, context);
    }
    // The display is shared process-wide by EGL; it is left initialised for other renderers.
  }
};

Renderer::Renderer(const World& world, const RenderOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->openDisplay();
  impl_->createContext();
  impl_->buildProgram();
  impl_->buildNoiseTexture();
  impl_->uploadMeshes(world);
}
Renderer::~Renderer() = default;

RenderedImages Renderer::render(const World& world, const CameraView& view) {
  if (world.visualParts().size() != impl_->parts.size())
    throw std::invalid_argument("renderer: world differs from the one the renderer was built for");
  return impl_->render(world, view, world.scene());
}
void Renderer::setOptions(const RenderOptions& options) { impl_->options = options; }
std::string Renderer::glRenderer() const {
  impl_->makeCurrent();
  return reinterpret_cast<const char*>(glGetString(GL_RENDERER));
}

}  // namespace servotree::sim
