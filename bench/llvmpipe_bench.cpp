// The peer comparison: the benchmark scene (bench/scenes/torus-8L*.json, docs/performance.md) through
// shadelab's prepared Renderer and through Mesa's llvmpipe running a GLSL program, in one run, on the
// same machine, with the ratio printed per row.
//
// llvmpipe's side is what a user writing GLSL gets: an OSMesa core-profile context, the torus in vertex
// buffers (positions and normals interleaved, the shared-vertex mesh of U·V vertices — the same
// triangles, corners and normals as shadelab's), glDrawElements, back faces culled, a depth test, and a
// program implementing the gl equation of SCENE_FORMAT.md for up to 8 lights:
//   colour = a_m·a_global + Σ_l (a_m·a_l + max(N·L, 0)·d_m·d_l + f·max(N·H, 0)^n·s_m·s_l),
//   f = 1 where N·L > 0, H = normalize(L + V), V = normalize(eye − P), clamped to [0, 1]
// (no attenuation and no spot: the benchmark's lights have none). Gouraud evaluates it per vertex in the
// vertex shader; Phong per fragment with the interpolated normal renormalised. A frame is glClear,
// glDrawElements and glFinish.
//
// shadelab's side: Renderer::prepare once, then render(settings) per frame (a linear float image).
// Both: 1920x1080, 3 warm-up frames, then the median of 15 timed frames, the two renderers' frames
// alternating (so that both see the same load on a shared machine); all cores (llvmpipe's
// LP_NUM_THREADS defaults to the core count, shadelab's threads = 0). Each row also checks that the two
// pictures agree: the share of pixels whose 8-bit values (round(255·c) of the linear colour, as GL
// writes it) differ by more than 8 in some channel.
//
// Usage: shadelab_bench_llvmpipe [--quick] [--frames N] [--write DIR]
//   --quick    the 10k torus only, 5 frames
//   --write    writes each row's two pictures as PNG (DIR/llvmpipe-*.png, DIR/shadelab-*.png)
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "shadelab/core/parallel.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/render/renderer.hpp"
#include "shadelab/shading/lighting.hpp"
#include "shadelab/tools/bench.hpp"

namespace {

using namespace shadelab;
using Clock = std::chrono::steady_clock;

constexpr int kWidth = 1920, kHeight = 1080;

struct Timing {
  double median_ms = 0.0, min_ms = 0.0;
};

double median(std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  const std::size_t n = ms.size();
  return n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
}

// `warmups` untimed frames of each, then `frames` timed frames of each, alternately: on a machine
// shared with other work both renderers see the same load, which a run of one then the other does not.
template <class A, class B>
std::pair<Timing, Timing> time_interleaved(int warmups, int frames, A&& a, B&& b) {
  for (int i = 0; i < warmups; ++i) {
    a();
    b();
  }
  std::vector<double> ms_a, ms_b;
  const auto timed = [](auto&& frame, std::vector<double>& out) {
    const auto start = Clock::now();
    frame();
    out.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  };
  for (int i = 0; i < frames; ++i) {
    timed(a, ms_a);
    timed(b, ms_b);
  }
  return {Timing{median(ms_a), *std::min_element(ms_a.begin(), ms_a.end())},
          Timing{median(ms_b), *std::min_element(ms_b.begin(), ms_b.end())}};
}

std::string load_average() {
  std::FILE* f = std::fopen("/proc/loadavg", "r");
  if (!f) return "unknown";
  char text[64] = {};
  const bool ok = std::fgets(text, sizeof text, f) != nullptr;
  std::fclose(f);
  std::string s = ok ? text : "unknown";
  return s.substr(0, s.find(' ', s.find(' ', s.find(' ') + 1) + 1));
}

const char* kLighting = R"(
uniform int light_count;
uniform vec3 light_position[8];
uniform vec3 light_ambient[8];
uniform vec3 light_diffuse[8];
uniform vec3 light_specular[8];
uniform vec3 global_ambient;
uniform vec3 eye;
uniform vec3 material_ambient;
uniform vec3 material_diffuse;
uniform vec3 material_specular;
uniform float shininess;
vec3 lit_gl(vec3 p, vec3 n) {
  vec3 c = material_ambient * global_ambient;
  vec3 v = normalize(eye - p);
  for (int i = 0; i < light_count; ++i) {
    vec3 l = normalize(light_position[i] - p);
    float nl = dot(n, l);
    c += material_ambient * light_ambient[i];
    if (nl > 0.0) {
      c += nl * material_diffuse * light_diffuse[i];
      float nh = max(dot(n, normalize(l + v)), 0.0);
      c += pow(nh, shininess) * material_specular * light_specular[i];
    }
  }
  return clamp(c, 0.0, 1.0);
}
)";

const char* kVertexMain = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 view_projection;
#if PER_VERTEX
out vec3 vertex_colour;
#else
out vec3 world_position;
out vec3 world_normal;
#endif
void main() {
  gl_Position = view_projection * vec4(position, 1.0);
#if PER_VERTEX
  vertex_colour = lit_gl(position, normalize(normal));
#else
  world_position = position;
  world_normal = normal;
#endif
}
)";

const char* kFragmentMain = R"(
#if PER_VERTEX
in vec3 vertex_colour;
#else
in vec3 world_position;
in vec3 world_normal;
#endif
out vec4 colour;
void main() {
#if PER_VERTEX
  colour = vec4(vertex_colour, 1.0);
#else
  colour = vec4(lit_gl(world_position, normalize(world_normal)), 1.0);
#endif
}
)";

GLuint compile(GLenum stage, bool per_vertex) {
  const GLuint shader = glCreateShader(stage);
  const char* parts[] = {per_vertex ? "#version 330 core\n#define PER_VERTEX 1\n" : "#version 330 core\n#define PER_VERTEX 0\n",
                         kLighting, stage == GL_VERTEX_SHADER ? kVertexMain : kFragmentMain};
  glShaderSource(shader, 3, parts, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("GLSL: ") + log);
  }
  return shader;
}

// Mesa's llvmpipe through OSMesa, drawing the benchmark torus with the GLSL program above.
class LlvmpipeGlsl {
 public:
  LlvmpipeGlsl() : buffer_(static_cast<std::size_t>(kWidth) * kHeight * 4) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context_ || !OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kWidth, kHeight))
      throw std::runtime_error("OSMesa: no OpenGL 3.3 core context");
    for (int per_vertex = 0; per_vertex < 2; ++per_vertex) {
      GLuint& program = programs_[per_vertex];
      program = glCreateProgram();
      glAttachShader(program, compile(GL_VERTEX_SHADER, per_vertex != 0));
      glAttachShader(program, compile(GL_FRAGMENT_SHADER, per_vertex != 0));
      glLinkProgram(program);
      GLint ok = 0;
      glGetProgramiv(program, GL_LINK_STATUS, &ok);
      if (!ok) throw std::runtime_error("GLSL: the program does not link");
    }
    glGenVertexArrays(1, &vao_);
    glGenBuffers(2, buffers_);
  }
  ~LlvmpipeGlsl() { OSMesaDestroyContext(context_); }

  std::string version() const {
    return std::string(reinterpret_cast<const char*>(glGetString(GL_VERSION))) + ", " +
           reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  }

  // The scene's one torus into the buffers, its camera, lights and material into the uniforms.
  void setup(const Scene& scene, const RenderSettings& settings, int segments_u, int segments_v) {
    const Mesh& mesh = scene.meshes[0];
    // The shared-vertex torus: vertex (i, j) of shadelab's seamed numbering i(V+1)+j is (i mod U)·V + (j mod V);
    // the seam's copies have exactly the positions and normals of column 0 and row 0 (SCENE_FORMAT.md).
    const auto shared = [&](std::uint32_t k) {
      const std::uint32_t v1 = static_cast<std::uint32_t>(segments_v) + 1;
      return (k / v1 % static_cast<std::uint32_t>(segments_u)) * static_cast<std::uint32_t>(segments_v) +
             k % v1 % static_cast<std::uint32_t>(segments_v);
    };
    std::vector<float> vertices(static_cast<std::size_t>(segments_u) * static_cast<std::size_t>(segments_v) * 6);
    for (std::uint32_t k = 0; k < mesh.positions.size(); ++k) {
      float* out = &vertices[6 * static_cast<std::size_t>(shared(k))];
      std::memcpy(out, &mesh.positions[k][0], 3 * sizeof(float));
      std::memcpy(out + 3, &mesh.normals[k][0], 3 * sizeof(float));
    }
    std::vector<std::uint32_t> indices(mesh.indices.size());
    for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = shared(mesh.indices[i]);
    index_count_ = static_cast<GLsizei>(indices.size());

    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, buffers_[0]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers_[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<const void*>(3 * sizeof(float)));

    const GLuint program = programs_[settings.shading == ShadingModel::gouraud ? 1 : 0];
    glUseProgram(program);
    const auto at = [&](const char* name) { return glGetUniformLocation(program, name); };
    const float aspect = static_cast<float>(kWidth) / kHeight;
    const Mat4 view_projection = scene.camera.projection(aspect) * scene.camera.view();
    glUniformMatrix4fv(at("view_projection"), 1, GL_FALSE, &view_projection[0][0]);
    std::vector<Vec3> position, ambient, diffuse, specular;
    for (const Light& light : scene.lights) {
      if (!light.enabled) continue;
      const auto& gl = std::get<GlLight>(light.source);
      position.push_back(Vec3(gl.position) / gl.position.w);
      ambient.push_back(gl.ambient);
      diffuse.push_back(gl.diffuse);
      specular.push_back(gl.specular);
    }
    const auto count = static_cast<GLsizei>(position.size());
    glUniform1i(at("light_count"), count);
    glUniform3fv(at("light_position"), count, &position[0][0]);
    glUniform3fv(at("light_ambient"), count, &ambient[0][0]);
    glUniform3fv(at("light_diffuse"), count, &diffuse[0][0]);
    glUniform3fv(at("light_specular"), count, &specular[0][0]);
    glUniform3fv(at("global_ambient"), 1, &settings.ambient[0]);
    glUniform3fv(at("eye"), 1, &scene.camera.eye[0]);
    const SurfaceMaterial& m = scene.materials[0].front;
    glUniform3fv(at("material_ambient"), 1, &m.ambient[0]);
    glUniform3fv(at("material_diffuse"), 1, &m.diffuse[0]);
    glUniform3fv(at("material_specular"), 1, &m.specular[0]);
    glUniform1f(at("shininess"), m.shininess);

    glViewport(0, 0, kWidth, kHeight);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  }

  void frame() {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
    glFinish();
  }

  // The framebuffer as 8-bit RGB, row 0 at the top (GL's row 0 is the bottom).
  std::vector<unsigned char> rgb() const {
    std::vector<unsigned char> out(static_cast<std::size_t>(kWidth) * kHeight * 3);
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x)
        for (int c = 0; c < 3; ++c)
          out[(static_cast<std::size_t>(y) * kWidth + x) * 3 + c] =
              buffer_[(static_cast<std::size_t>(kHeight - 1 - y) * kWidth + x) * 4 + c];
    return out;
  }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
  GLuint programs_[2] = {0, 0}, vao_ = 0, buffers_[2] = {0, 0};
  GLsizei index_count_ = 0;
};

// round(255·c) of the clamped linear colour, as GL writes its framebuffer.
int to_byte(float c) { return static_cast<int>(std::lround(255.0f * std::clamp(c, 0.0f, 1.0f))); }

// The share of pixels where some channel differs by more than 8 of 255.
double disagreeing_share(const Image& ours, const std::vector<unsigned char>& theirs) {
  std::size_t bad = 0;
  for (std::size_t i = 0; i < ours.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c)
      if (std::abs(to_byte(ours.pixels[i][c]) - theirs[3 * i + static_cast<std::size_t>(c)]) > 8) {
        ++bad;
        break;
      }
  return static_cast<double>(bad) / static_cast<double>(ours.pixels.size());
}

Image from_rgb(const std::vector<unsigned char>& rgb) {
  Image image(kWidth, kHeight);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = Vec3(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]) / 255.0f;
  return image;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  int frames = 15;
  std::string write_dir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") quick = true;
    else if (a == "--frames" && i + 1 < argc) frames = std::atoi(argv[++i]);
    else if (a == "--write" && i + 1 < argc) write_dir = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--quick] [--frames N] [--write DIR]\n", argv[0]);
      return 2;
    }
  }
  if (quick) frames = std::min(frames, 5);
  if (frames < 1) {
    std::fprintf(stderr, "%s: --frames must be at least 1\n", argv[0]);
    return 2;
  }
  constexpr int kWarmups = 3;
  try {
    LlvmpipeGlsl gl;
    std::printf("The benchmark torus at %dx%d: shadelab's prepared Renderer against %s (GLSL program),\n"
                "median of %d frames each (alternately) after %d warm-ups, all %d cores, load average %s;\n"
                "'differ' = share of pixels more than 8/255 apart\n",
                kWidth, kHeight, gl.version().c_str(), frames, kWarmups, resolve_threads(0), load_average().c_str());
    std::printf("%-10s %-8s %-7s %12s %12s %7s %8s\n", "triangles", "shading", "lights", "shadelab ms", "llvmpipe ms",
                "ratio", "differ");
    for (const TorusSize& size : kBenchTorusSizes) {
      if (quick && std::string(size.name) != "10k") continue;
      for (int lights : {8, 1})
        for (ShadingModel shading : {ShadingModel::gouraud, ShadingModel::phong}) {
          const Scene scene = benchmark_torus_scene(size.segments_u, size.segments_v, lights);
          RenderSettings settings = scene.settings;
          settings.shading = shading;
          settings.threads = 0;
          settings.output = OutputEncoding::linear;
          gl.setup(scene, settings, size.segments_u, size.segments_v);
          Renderer renderer(scene);
          renderer.prepare(settings);
          Image ours;
          const auto [shadelab, peer] =
              time_interleaved(kWarmups, frames, [&] { ours = renderer.render(settings); }, [&] { gl.frame(); });
          const std::vector<unsigned char> theirs = gl.rgb();
          std::printf("%-10s %-8s %-7d %12.1f %12.1f %7.2f %7.2f%%\n", size.name, std::string(to_string(shading)).c_str(),
                      lights, shadelab.median_ms, peer.median_ms, shadelab.median_ms / peer.median_ms,
                      100.0 * disagreeing_share(ours, theirs));
          std::fflush(stdout);
          if (!write_dir.empty()) {
            const std::string tag = std::string(size.name) + "-" + std::string(to_string(shading)) + "-" + std::to_string(lights) + "L";
            write_image(write_dir + "/shadelab-" + tag + ".png", ours, EncodeSettings{0.0f, OutputEncoding::linear});
            write_image(write_dir + "/llvmpipe-" + tag + ".png", from_rgb(theirs), EncodeSettings{0.0f, OutputEncoding::linear});
          }
        }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 1;
  }
  return 0;
}
