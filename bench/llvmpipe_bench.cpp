// The peer benchmark: the same frame through shadelab's rasterizer and through Mesa's llvmpipe
// (OSMesa, fixed-function OpenGL with vertex arrays and glDrawElements, glFinish to end the frame).
//
// The frame: the benchmark torus of SCENE_FORMAT.md at 1920x1080, one positional light, the gl
// lighting model with Gouraud shading against GL_SMOOTH fixed-function lighting — the same work,
// per-vertex lighting and interpolated colours, a depth test. Segments 1024 x 512 give 1,048,576
// triangles. Both use every core (llvmpipe's LP_NUM_THREADS defaults to the core count).
#include <benchmark/benchmark.h>

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <stdexcept>
#include <vector>

#include "shadelab/render/render.hpp"
#include "shadelab/tools/bench.hpp"

namespace {

using namespace shadelab;

constexpr int kWidth = 1920, kHeight = 1080;

Scene torus_frame(int segments_u, int segments_v) {
  Scene scene = benchmark_torus_scene(segments_u, segments_v);
  scene.settings.width = kWidth;
  scene.settings.height = kHeight;
  scene.settings.lighting = LightingModel::gl;
  scene.settings.shading = ShadingModel::gouraud;
  return scene;
}

void BM_shadelab_raster(benchmark::State& state) {
  const Scene scene = torus_frame(static_cast<int>(state.range(0)), static_cast<int>(state.range(0)) / 2);
  for (auto _ : state) {
    Image image = render(scene, scene.settings);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  state.counters["triangles"] = static_cast<double>(scene.triangle_count());
}

// Mesa's llvmpipe, drawing the same torus with the same matrices and fixed-function lighting.
class Llvmpipe {
 public:
  Llvmpipe() : buffer_(static_cast<std::size_t>(kWidth) * kHeight * 4) {
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!context_ || !OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kWidth, kHeight))
      throw std::runtime_error("OSMesa: no context");
  }
  ~Llvmpipe() { OSMesaDestroyContext(context_); }

  void setup(const Scene& scene) {
    const Mesh& mesh = scene.meshes[0];
    const float aspect = static_cast<float>(kWidth) / kHeight;
    glViewport(0, 0, kWidth, kHeight);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(&scene.camera.projection(aspect)[0][0]);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(&scene.camera.view()[0][0]);
    const auto& light = std::get<GlLight>(scene.lights[0].source);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, &light.position[0]);
    const Vec4 diffuse(light.diffuse, 1.0f), specular(light.specular, 1.0f);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, &diffuse[0]);
    glLightfv(GL_LIGHT0, GL_SPECULAR, &specular[0]);
    const SurfaceMaterial& m = scene.materials[0].front;
    const Vec4 md(m.diffuse, 1.0f), ms(m.specular, 1.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, &md[0]);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, &ms[0]);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
    glNormalPointer(GL_FLOAT, 0, mesh.normals.data());
    indices_ = &mesh.indices;
  }

  void frame() {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices_->size()), GL_UNSIGNED_INT, indices_->data());
    glFinish();
  }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
  const std::vector<std::uint32_t>* indices_ = nullptr;
};

void BM_llvmpipe(benchmark::State& state) {
  const Scene scene = torus_frame(static_cast<int>(state.range(0)), static_cast<int>(state.range(0)) / 2);
  Llvmpipe gl;
  gl.setup(scene);
  for (auto _ : state) gl.frame();
  state.counters["triangles"] = static_cast<double>(scene.triangle_count());
}

}  // namespace

BENCHMARK(BM_shadelab_raster)->Arg(64)->Arg(256)->Arg(1024)->ArgName("segments")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_llvmpipe)->Arg(64)->Arg(256)->Arg(1024)->ArgName("segments")->Unit(benchmark::kMillisecond)->UseRealTime();
