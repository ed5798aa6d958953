// tests/gl_reference/gl_reference_test.cpp — the `gl` lighting model held to OpenGL itself.
//
// The same scene (meshes, several positional lights with different attenuation, a spot, a
// directional light, the local viewer) is drawn by Mesa's fixed-function pipeline through OSMesa
// and by shadelab, with GL_SMOOTH against gouraud and GL_FLAT (the provoking, last, vertex's colour)
// against flat, and the 8-bit framebuffers are compared away from silhouettes.
//
// A second check needs no rasterizer: GL's feedback mode returns the colours Mesa lit at each
// vertex, before rasterisation, and they are compared with shadelab's shade() at the same vertices.
// When the image comparison fails, that test says whether the lighting equation or the
// rasterizer (interpolation, coverage, rounding) is to blame.
//
// What Debian's Mesa 22.3.6 OSMesa does (renderer "llvmpipe (LLVM 15.0.6, 256 bits)", GL 4.5
// compatibility profile), as these tests measure it:
//  * vertex lighting is Mesa's generated fixed-function vertex program run in float (f = 0 where
//    N·L ≤ 0, as the spec says); its colours agree with shadelab's shade() to ~5e-4/255 at worst
//    (pow and rsqrt are LLVM approximations), far below half an 8-bit step;
//  * colours are interpolated perspective-correctly (with 1/w) — MesaInterpolatesColoursPerspective-
//    Correct finds 0/255 from the perspective-correct value on every pixel and up to 141/255 from the
//    affine one (measured with GL_PERSPECTIVE_CORRECTION_HINT left at its default, GL_DONT_CARE);
//  * the float → 8-bit framebuffer conversion rounds to nearest, round(255·c): the same test and the
//    GL_FLAT comparisons find not a single pixel one step off, which truncation would give in half;
//  * GL_SMOOTH images then differ from shadelab's only by 1/255 on about 1% of interior pixels, where
//    the two interpolations land within float rounding of a .5 step.
#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "osmesa_renderer.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/image/encode.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/scene/primitives.hpp"
#include "shadelab/shading/lighting.hpp"
#include "support/support.hpp"

namespace shadelab {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;

Light gl_light(Vec4 position, Vec3 ambient, Vec3 diffuse, Vec3 specular, Vec3 attenuation) {
  GlLight l;
  l.position = position;
  l.ambient = ambient;
  l.diffuse = diffuse;
  l.specular = specular;
  l.attenuation = attenuation;
  return Light{l};
}

// Four lights of every kind GL has: two positional with different attenuation, a spot (cutoff 30,
// exponent 10), and a directional one.
std::vector<Light> reference_lights() {
  std::vector<Light> lights;
  lights.push_back(gl_light({3.0f, 4.0f, 3.0f, 1.0f}, Vec3(0.05f), Vec3(0.8f, 0.8f, 0.75f), Vec3(1.0f),
                            {1.0f, 0.05f, 0.01f}));
  lights.push_back(gl_light({-3.0f, 1.0f, 2.0f, 1.0f}, Vec3(0.02f, 0.02f, 0.04f), Vec3(0.3f, 0.4f, 0.8f),
                            Vec3(0.5f), {0.5f, 0.1f, 0.02f}));
  // Aimed at the torus, 37° from the sphere's centre: the cone's edge crosses the sphere.
  Light spot = gl_light({0.5f, 2.5f, 2.5f, 1.0f}, Vec3(0.0f), Vec3(0.9f, 0.6f, 0.3f), Vec3(1.0f), {1.0f, 0.0f, 0.0f});
  auto& s = std::get<GlLight>(spot.source);
  s.spot_direction = Vec3(0.75f, -2.5f, -2.5f);  // not unit: GL and shadelab both normalise it
  s.spot_cutoff = 30.0f;
  s.spot_exponent = 10.0f;
  lights.push_back(spot);
  lights.push_back(gl_light({-0.5f, 0.3f, 1.0f, 0.0f}, Vec3(0.0f), Vec3(0.2f, 0.2f, 0.25f), Vec3(0.2f),
                            {1.0f, 0.0f, 0.0f}));
  return lights;
}

Material reference_material() {
  Material m;
  m.name = "copper-ish";
  m.front.ambient = Vec3(0.2f, 0.15f, 0.1f);
  m.front.diffuse = Vec3(0.7f, 0.5f, 0.3f);
  m.front.specular = Vec3(0.6f);
  m.front.shininess = 20.0f;
  m.front.emission = Vec3(0.03f, 0.02f, 0.05f);  // keeps every lit pixel off the black background
  m.back = m.front;
  m.back.diffuse = Vec3(0.2f, 0.4f, 0.8f);
  m.back.ambient = Vec3(0.1f, 0.1f, 0.2f);
  m.back.specular = Vec3(0.3f);
  m.back.shininess = 8.0f;
  return m;
}

RenderSettings reference_settings(ShadingModel shading, bool two_sided = false) {
  RenderSettings s;
  s.width = kWidth;
  s.height = kHeight;
  s.lighting = LightingModel::gl;
  s.shading = shading;
  s.local_viewer = true;
  s.two_sided = two_sided;
  s.ambient = Vec3(0.2f);
  s.background = Vec3(0.0f);
  s.output = OutputEncoding::linear;
  s.exposure = 0.0f;
  return s;
}

// A sphere and a torus tilted to show its hole and to hide part of itself (an inner silhouette).
Scene closed_meshes_scene() {
  Scene scene;
  scene.name = "gl_reference: sphere and torus";
  scene.camera.eye = Vec3(0.0f, 1.2f, 4.5f);
  scene.camera.target = Vec3(0.0f, 0.0f, 0.0f);
  scene.camera.fov_y = 45.0f;
  scene.camera.near = 0.5f;
  scene.camera.far = 20.0f;
  scene.materials.push_back(reference_material());
  scene.lights = reference_lights();
  scene.meshes.push_back(make_sphere(1.0f, 48, 24));
  scene.meshes.push_back(make_torus(0.8f, 0.3f, 48, 24));
  scene.objects.push_back(Object{0, 0, translate(Vec3(-1.15f, 0.0f, 0.0f))});
  scene.objects.push_back(Object{1, 0, translate(Vec3(1.25f, 0.0f, 0.0f)) * rotate(35.0f, Vec3(1.0f, 0.0f, 0.0f))});
  return scene;
}

// Two open planes: one facing the camera, one turned so that the camera sees its back.
Scene open_planes_scene() {
  Scene scene = closed_meshes_scene();
  scene.name = "gl_reference: a plane seen from the front and one from the back";
  scene.meshes.clear();
  scene.objects.clear();
  scene.meshes.push_back(make_plane(Vec2(1.8f, 1.8f), 12, 12));
  // The plane's normal is +Y; tip it toward the camera (front) or away from it (back showing).
  scene.objects.push_back(Object{0, 0, translate(Vec3(-1.1f, 0.0f, 0.0f)) * rotate(70.0f, Vec3(1.0f, 0.0f, 0.0f)) *
                                           rotate(20.0f, Vec3(0.0f, 0.0f, 1.0f))});
  scene.objects.push_back(Object{0, 0, translate(Vec3(1.1f, 0.0f, 0.0f)) * rotate(-110.0f, Vec3(1.0f, 0.0f, 0.0f)) *
                                           rotate(-20.0f, Vec3(0.0f, 0.0f, 1.0f))});
  return scene;
}

// Two single-quad planes (two triangles each) steeply receding from the camera: across such large
// triangles affine and perspective-correct colour interpolation differ by many 8-bit steps, so
// agreement here shows that both renderers interpolate the same way (perspective-correct).
Scene large_triangles_scene() {
  Scene scene = closed_meshes_scene();
  scene.name = "gl_reference: two large receding quads";
  scene.meshes.clear();
  scene.objects.clear();
  scene.meshes.push_back(make_plane(Vec2(2.0f, 6.0f), 1, 1));
  scene.objects.push_back(Object{0, 0, translate(Vec3(-1.1f, -0.6f, -1.0f)) * rotate(15.0f, Vec3(1.0f, 0.0f, 0.0f))});
  scene.objects.push_back(Object{0, 0, translate(Vec3(1.1f, -0.6f, -1.0f)) * rotate(15.0f, Vec3(0.0f, 1.0f, 0.0f))});
  // A light close to the near ends, falling off fast: bright near vertices, dark far ones.
  scene.lights = {gl_light({0.0f, 0.2f, 1.8f, 1.0f}, Vec3(0.0f), Vec3(1.0f, 0.9f, 0.8f), Vec3(0.5f), {0.2f, 0.0f, 0.6f})};
  return scene;
}

// ---- comparing two 8-bit framebuffers away from silhouettes --------------------------------------

struct Agreement {
  long interior_pixels = 0;
  std::array<double, 3> mean_per_channel{};  // in 8-bit steps
  double mean = 0.0;                         // over all channels
  int max = 0;
  std::array<long, 4> histogram{};           // pixels whose largest |Δ| is 0, 1, 2, ≥3 steps
  int max_x = -1, max_y = -1;
};

std::vector<std::uint8_t> quantize(const Image& image) {
  std::vector<std::uint8_t> out(image.pixels.size() * 3);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) out[3 * i + c] = quantize_8bit(image.pixels[i][c]);
  return out;
}

Image to_image(const std::vector<std::uint8_t>& rgb, int width, int height) {
  Image image(width, height);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = Vec3(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]) / 255.0f;
  return image;
}

// Eye-space distance from a window depth in [0,1] under gluPerspective(near, far).
float eye_distance(float window_depth, float near, float far) {
  const float z_ndc = 2.0f * window_depth - 1.0f;
  return 2.0f * near * far / (far + near - z_ndc * (far - near));
}

// Interior: covered (not the background) in both images, not at a depth discontinuity (where one
// surface hides another: an inner silhouette), and the same for every pixel within 2 pixels.
std::vector<bool> interior_mask(const test::GlFrame& gl, const std::vector<std::uint8_t>& ours,
                                const Camera& camera, Vec3 background) {
  const int w = gl.width, h = gl.height;
  std::array<std::uint8_t, 3> bg{quantize_8bit(background.x), quantize_8bit(background.y), quantize_8bit(background.z)};
  auto at = [w](int x, int y) { return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + x; };
  std::vector<bool> usable(gl.rgb.size() / 3, false);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = at(x, y);
      bool covered_gl = false, covered_ours = false;
      for (int c = 0; c < 3; ++c) {
        covered_gl |= gl.rgb[3 * i + c] != bg[c];
        covered_ours |= ours[3 * i + c] != bg[c];
      }
      usable[i] = covered_gl && covered_ours;
    }
  // Depth discontinuities: a jump of more than 2% of the distance to a 4-neighbour.
  std::vector<bool> keep = usable;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!usable[at(x, y)]) continue;
      const float d = eye_distance(gl.depth[at(x, y)], camera.near, camera.far);
      const int neighbours[4][2] = {{x + 1, y}, {x - 1, y}, {x, y + 1}, {x, y - 1}};
      for (const auto& n : neighbours) {
        if (n[0] < 0 || n[1] < 0 || n[0] >= w || n[1] >= h) continue;
        const float dn = eye_distance(gl.depth[at(n[0], n[1])], camera.near, camera.far);
        if (std::fabs(dn - d) > 0.02f * d) keep[at(x, y)] = false;
      }
    }
  // Erode by 2 pixels (Chebyshev distance).
  std::vector<bool> interior(keep.size(), false);
  for (int y = 2; y < h - 2; ++y)
    for (int x = 2; x < w - 2; ++x) {
      bool all = true;
      for (int dy = -2; dy <= 2 && all; ++dy)
        for (int dx = -2; dx <= 2 && all; ++dx) all = keep[at(x + dx, y + dy)];
      interior[at(x, y)] = all;
    }
  return interior;
}

Agreement measure(const test::GlFrame& gl, const std::vector<std::uint8_t>& ours, const std::vector<bool>& interior) {
  Agreement a;
  std::array<double, 3> sum{};
  for (std::size_t i = 0; i < interior.size(); ++i) {
    if (!interior[i]) continue;
    ++a.interior_pixels;
    int largest = 0;
    for (int c = 0; c < 3; ++c) {
      const int diff = std::abs(static_cast<int>(gl.rgb[3 * i + c]) - static_cast<int>(ours[3 * i + c]));
      sum[c] += diff;
      largest = std::max(largest, diff);
    }
    ++a.histogram[static_cast<std::size_t>(std::min(largest, 3))];
    if (largest > a.max) {
      a.max = largest;
      a.max_x = static_cast<int>(i % static_cast<std::size_t>(gl.width));
      a.max_y = static_cast<int>(i / static_cast<std::size_t>(gl.width));
    }
  }
  if (a.interior_pixels > 0) {
    for (int c = 0; c < 3; ++c) a.mean_per_channel[c] = sum[c] / static_cast<double>(a.interior_pixels);
    a.mean = (sum[0] + sum[1] + sum[2]) / (3.0 * static_cast<double>(a.interior_pixels));
  }
  return a;
}

std::string describe(const std::string& label, const Agreement& a) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << label << ": mean |Δ| = " << a.mean << "/255 (r " << a.mean_per_channel[0]
    << ", g " << a.mean_per_channel[1] << ", b " << a.mean_per_channel[2] << ") over " << a.interior_pixels
    << " interior pixels, max " << a.max << "/255";
  if (a.max > 0) s << " at (" << a.max_x << ", " << a.max_y << ")";
  s << "; pixels by largest |Δ|: 0: " << a.histogram[0] << ", 1: " << a.histogram[1] << ", 2: " << a.histogram[2]
    << ", >=3: " << a.histogram[3];
  return s.str();
}

// Renders `scene` both ways, writes the images for a person to look at, and checks the agreement.
void expect_agreement(const Scene& scene, const RenderSettings& settings, test::GlShadeModel gl_shade,
                      const std::string& label) {
  const test::GlFrame gl = test::render_with_osmesa(scene, settings, gl_shade);
  std::cout << "OpenGL reference: " << gl.renderer << ", " << gl.version << "\n";

  const std::filesystem::path dir = test::output_dir();
  const EncodeSettings raw{0.0f, OutputEncoding::linear};  // the framebuffer values, byte for byte
  const Image gl_image = gl.to_image();
  write_image((dir / "osmesa.png").string(), gl_image, raw);

  Image linear;
  ASSERT_NO_THROW(linear = render(scene, settings)) << "shadelab could not render the scene";
  ASSERT_EQ(linear.width, settings.width);
  ASSERT_EQ(linear.height, settings.height);
  const std::vector<std::uint8_t> ours = quantize(linear);
  const Image our_image = to_image(ours, linear.width, linear.height);
  write_image((dir / "shadelab.png").string(), our_image, raw);
  write_image((dir / "diff_x32.png").string(), difference_image(gl_image, our_image, 32.0f), raw);

  const std::vector<bool> interior = interior_mask(gl, ours, scene.camera, settings.background);
  Image mask(gl.width, gl.height);
  for (std::size_t i = 0; i < interior.size(); ++i) mask.pixels[i] = Vec3(interior[i] ? 1.0f : 0.0f);
  write_image((dir / "interior_mask.png").string(), mask, raw);

  const Agreement a = measure(gl, ours, interior);
  std::cout << describe(label, a) << "\n  images: " << dir.string() << "/{osmesa,shadelab,diff_x32,interior_mask}.png\n";
  ASSERT_GT(a.interior_pixels, 5000) << "the scene should cover a good part of the image";
  EXPECT_LT(a.mean, 0.5) << describe(label, a);
}

// ---- the image tests -------------------------------------------------------------------------------

TEST(GlReference, GouraudMatchesGlSmooth) {
  expect_agreement(closed_meshes_scene(), reference_settings(ShadingModel::gouraud), test::GlShadeModel::smooth,
                   "gl vs OSMesa (GL_SMOOTH)");
}

TEST(GlReference, FlatMatchesGlFlat) {
  expect_agreement(closed_meshes_scene(), reference_settings(ShadingModel::flat), test::GlShadeModel::flat,
                   "gl vs OSMesa (GL_FLAT)");
}

TEST(GlReference, TwoSidedGouraudMatchesGlSmooth) {
  expect_agreement(open_planes_scene(), reference_settings(ShadingModel::gouraud, true), test::GlShadeModel::smooth,
                   "gl vs OSMesa (GL_SMOOTH, GL_LIGHT_MODEL_TWO_SIDE)");
}

TEST(GlReference, TwoSidedFlatMatchesGlFlat) {
  expect_agreement(open_planes_scene(), reference_settings(ShadingModel::flat, true), test::GlShadeModel::flat,
                   "gl vs OSMesa (GL_FLAT, GL_LIGHT_MODEL_TWO_SIDE)");
}

TEST(GlReference, LargeTrianglesGouraudMatchesGlSmooth) {
  expect_agreement(large_triangles_scene(), reference_settings(ShadingModel::gouraud), test::GlShadeModel::smooth,
                   "gl vs OSMesa (GL_SMOOTH, large receding triangles)");
}

// Mesa itself, with lighting off: one triangle receding in depth with red, green and blue corners.
// Each pixel's colour must be the perspective-correct interpolation Σ bᵢcᵢ/wᵢ / Σ bᵢ/wᵢ (bᵢ the
// screen-space barycentrics), to within one 8-bit step, and far from the affine Σ bᵢcᵢ.
TEST(GlReference, MesaInterpolatesColoursPerspectiveCorrect) {
  constexpr int w = 64, h = 64;
  test::OffscreenGl gl(w, h);
  const Mat4 projection = perspective(60.0f, 1.0f, 0.5f, 50.0f);
  const std::array<Vec4, 3> eye = {Vec4(-1.5f, -1.2f, -1.0f, 1.0f), Vec4(1.5f, -1.2f, -1.0f, 1.0f),
                                   Vec4(0.0f, 10.0f, -12.0f, 1.0f)};
  const std::array<Vec3, 3> colour = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  glViewport(0, 0, w, h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_DITHER);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(&projection[0][0]);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_TRIANGLES);
  for (int v = 0; v < 3; ++v) {
    glColor3f(colour[v].r, colour[v].g, colour[v].b);
    glVertex3f(eye[v].x, eye[v].y, eye[v].z);
  }
  glEnd();
  glFinish();

  std::array<Vec2, 3> window;
  std::array<float, 3> clip_w;
  for (int v = 0; v < 3; ++v) {
    const Vec4 clip = projection * eye[v];
    clip_w[v] = clip.w;
    window[v] = Vec2((clip.x / clip.w * 0.5f + 0.5f) * w, (clip.y / clip.w * 0.5f + 0.5f) * h);  // GL y-up
  }
  auto edge = [](Vec2 a, Vec2 b, Vec2 p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); };
  const float area = edge(window[0], window[1], window[2]);
  int pixels = 0, worst_perspective = 0, worst_affine = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Vec2 p(x + 0.5f, y + 0.5f);
      const std::array<float, 3> b = {edge(window[1], window[2], p) / area, edge(window[2], window[0], p) / area,
                                      edge(window[0], window[1], p) / area};
      if (b[0] < 0.02f || b[1] < 0.02f || b[2] < 0.02f) continue;  // well inside only
      Vec3 affine(0.0f), weighted(0.0f);
      float weight = 0.0f;
      for (int v = 0; v < 3; ++v) {
        affine += b[v] * colour[v];
        weighted += b[v] / clip_w[v] * colour[v];
        weight += b[v] / clip_w[v];
      }
      const Vec3 correct = weighted / weight;
      const std::uint8_t* stored = &gl.rgba()[4 * (static_cast<std::size_t>(y) * w + x)];  // GL's row 0 = bottom
      for (int c = 0; c < 3; ++c) {
        worst_perspective = std::max(worst_perspective, std::abs(stored[c] - quantize_8bit(correct[c])));
        worst_affine = std::max(worst_affine, std::abs(stored[c] - quantize_8bit(affine[c])));
      }
      ++pixels;
    }
  std::cout << "Mesa colour interpolation over " << pixels << " pixels: max |Δ| from perspective-correct "
            << worst_perspective << "/255, from affine " << worst_affine << "/255\n";
  ASSERT_GT(pixels, 300);
  EXPECT_LE(worst_perspective, 1);
  EXPECT_GT(worst_affine, 20);
}

// ---- the lighting equation alone, vertex by vertex, through GL's feedback mode ---------------------

// Mesa's lit colour of every vertex (after clamping, before rasterisation), in draw order, and
// whether its triangle faced front. Feedback returns the colour GL chose for the triangle's side.
struct FedBackVertex {
  Vec3 colour;
  bool front_facing;
};

std::vector<FedBackVertex> feedback_vertex_colours(const Scene& scene, const RenderSettings& settings) {
  test::OffscreenGl gl(settings.width, settings.height);
  std::size_t triangles = 0;
  for (const Object& o : scene.objects) triangles += scene.meshes[o.mesh].triangle_count();
  // GL_3D_COLOR in RGBA mode: token, count, then x y z r g b a per vertex.
  std::vector<GLfloat> feedback(triangles * (2 + 3 * 7) + 64);
  glFeedbackBuffer(static_cast<GLsizei>(feedback.size()), GL_3D_COLOR, feedback.data());
  glRenderMode(GL_FEEDBACK);
  test::draw_scene_gl(scene, settings, test::GlShadeModel::smooth);
  const GLint used = glRenderMode(GL_RENDER);
  if (used < 0) throw std::runtime_error("the feedback buffer overflowed");

  std::vector<FedBackVertex> out;
  for (GLint i = 0; i < used;) {
    const auto token = static_cast<GLint>(feedback[static_cast<std::size_t>(i++)]);
    if (token != GL_POLYGON_TOKEN) throw std::runtime_error("unexpected feedback token " + std::to_string(token));
    const auto count = static_cast<GLint>(feedback[static_cast<std::size_t>(i++)]);
    if (count != 3) throw std::runtime_error("a triangle came back with " + std::to_string(count) + " vertices (clipped?)");
    std::array<Vec3, 3> window;
    std::array<Vec3, 3> colour;
    for (int v = 0; v < 3; ++v) {
      const GLfloat* f = &feedback[static_cast<std::size_t>(i)];
      window[v] = Vec3(f[0], f[1], f[2]);
      colour[v] = Vec3(f[3], f[4], f[5]);
      i += 7;
    }
    // Counter-clockwise in GL's y-up window coordinates is a front face.
    const float area = (window[1].x - window[0].x) * (window[2].y - window[0].y) -
                       (window[2].x - window[0].x) * (window[1].y - window[0].y);
    for (int v = 0; v < 3; ++v) out.push_back({colour[v], area > 0.0f});
  }
  return out;
}

void expect_vertex_lighting_agrees(const Scene& scene, const RenderSettings& settings, const std::string& label) {
  const std::vector<FedBackVertex> mesa = feedback_vertex_colours(scene, settings);
  const std::vector<ShadingLight> lights = prepare_lights(scene.lights);
  const ShadingContext context = make_shading_context(scene, settings, lights);
  std::size_t k = 0;
  double sum = 0.0, worst = 0.0;
  long back_faces = 0;
  std::string worst_where;
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const Object& object = scene.objects[o];
    const Mesh& mesh = scene.meshes[object.mesh];
    const Mat3 normals = normal_matrix(object.transform);
    for (const std::uint32_t index : mesh.indices) {
      ASSERT_LT(k, mesa.size()) << "Mesa returned fewer vertices than were drawn";
      SurfacePoint point;
      point.position = transform_point(object.transform, mesh.positions[index]);
      point.normal = glm::normalize(normals * mesh.normals[index]);
      point.front_facing = mesa[k].front_facing;
      back_faces += point.front_facing ? 0 : 1;
      const Vec3 ours = shade(context, point, scene.materials[object.material]);
      for (int c = 0; c < 3; ++c) {
        const double diff = std::fabs(static_cast<double>(ours[c]) - mesa[k].colour[c]);
        sum += diff;
        if (diff > worst) {
          worst = diff;
          std::ostringstream where;
          where << "object " << o << " vertex " << index << " channel " << c << ": shadelab " << ours[c] << ", Mesa "
                << mesa[k].colour[c];
          worst_where = where.str();
        }
      }
      ++k;
    }
  }
  EXPECT_EQ(k, mesa.size());
  const double mean = sum / (3.0 * static_cast<double>(k));
  std::cout << std::scientific << std::setprecision(2) << label << ": " << k << " vertices (" << back_faces / 3
            << " back-facing triangles), mean |Δ| = " << mean * 255.0 << "/255, max " << worst * 255.0 << "/255 ("
            << worst_where << ")\n"
            << std::defaultfloat;
  EXPECT_LT(worst * 255.0, 0.5) << worst_where;
}

TEST(GlReference, VertexLightingMatchesMesaFeedback) {
  expect_vertex_lighting_agrees(closed_meshes_scene(), reference_settings(ShadingModel::gouraud),
                                "gl vertex colours vs Mesa feedback");
}

TEST(GlReference, TwoSidedVertexLightingMatchesMesaFeedback) {
  expect_vertex_lighting_agrees(open_planes_scene(), reference_settings(ShadingModel::gouraud, true),
                                "gl vertex colours vs Mesa feedback (two-sided)");
}

TEST(GlReference, NonLocalViewerVertexLightingMatchesMesaFeedback) {
  RenderSettings settings = reference_settings(ShadingModel::gouraud);
  settings.local_viewer = false;
  expect_vertex_lighting_agrees(closed_meshes_scene(), settings, "gl vertex colours vs Mesa feedback (infinite viewer)");
}

}  // namespace
}  // namespace shadelab
