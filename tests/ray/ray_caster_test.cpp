// tests/ray/ray_caster_test.cpp — the ray back end: shading rules, facing, threads, shadows.
//
// Owns: tests of include/shadelab/ray/ray_caster.hpp. Must not touch: library code.
#include <gtest/gtest.h>

#include <optional>

#include "ray_test_helpers.hpp"
#include "shadelab/ray/ray_caster.hpp"
#include "shadelab/shading/lighting.hpp"

namespace {

using namespace shadelab;
using namespace shadelab::ray_test;

// A single triangle facing the camera, with three different vertex normals.
Mesh tilted_normal_triangle() {
  Mesh m;
  m.positions = {Vec3(-1.5f, -1.0f, 0.0f), Vec3(1.5f, -1.2f, 0.0f), Vec3(0.2f, 1.4f, 0.0f)};
  m.normals = {glm::normalize(Vec3(-0.5f, -0.2f, 1.0f)), glm::normalize(Vec3(0.6f, -0.1f, 1.0f)),
               glm::normalize(Vec3(0.0f, 0.7f, 1.0f))};
  m.indices = {0, 1, 2};
  return m;
}

Scene triangle_scene(LightingModel lighting, ShadingModel shading) {
  Scene s = small_scene(33, 33);
  s.camera.eye = Vec3(0, 0, 4);
  s.camera.target = Vec3(0, 0, 0);
  s.camera.fov_y = 60.0f;
  add_object(s, tilted_normal_triangle(), add_material(s, Vec3(0.8f, 0.5f, 0.3f), Vec3(0.5f), 20.0f));
  add_point_light(s, Vec3(1.0f, 2.0f, 3.0f), 200.0f);
  s.settings.lighting = lighting;
  s.settings.shading = shading;
  return s;
}

// The hit of the centre pixel's ray, found independently of the ray caster.
struct CentreHit {
  Vec3 barycentric;
  Vec3 position;
};
CentreHit centre_hit(const Scene& s) {
  const Ray ray = camera_ray(s.camera, s.settings.width, s.settings.height, 16.5f, 16.5f);
  const Mesh& m = s.meshes[0];
  const std::vector<WorldTriangle> tris{{m.positions[0], m.positions[1], m.positions[2]}};
  const TriangleHit hit = BruteForce(tris).intersect(ray);
  EXPECT_TRUE(hit.found());
  const Vec3 b = hit.barycentric;
  return {b, b.x * m.positions[0] + b.y * m.positions[1] + b.z * m.positions[2]};
}

void expect_near(Vec3 a, Vec3 b, float tol = 1e-5f) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], tol * (1.0f + std::abs(b[c]))) << "channel " << c;
}

TEST(RayCaster, PhongShadesTheInterpolatedNormalAtTheHit) {
  const Scene s = triangle_scene(LightingModel::blinn_phong, ShadingModel::phong);
  const Image image = render_ray(s, s.settings);
  const auto lights = prepare_lights(s.lights);
  const ShadingContext c = make_shading_context(s, s.settings, lights);
  const CentreHit h = centre_hit(s);
  const Mesh& m = s.meshes[0];
  const Vec3 n = glm::normalize(h.barycentric.x * m.normals[0] + h.barycentric.y * m.normals[1] + h.barycentric.z * m.normals[2]);
  expect_near(image.at(16, 16), shade(c, SurfacePoint{h.position, n, true}, s.materials[0]));
  EXPECT_EQ(image.at(0, 0), s.settings.background);
}

TEST(RayCaster, GouraudInterpolatesTheVertexColours) {
  const Scene s = triangle_scene(LightingModel::phong, ShadingModel::gouraud);
  const Image image = render_ray(s, s.settings);
  const auto lights = prepare_lights(s.lights);
  const ShadingContext c = make_shading_context(s, s.settings, lights);
  const CentreHit h = centre_hit(s);
  const Mesh& m = s.meshes[0];
  Vec3 expected(0.0f);
  for (int k = 0; k < 3; ++k) expected += h.barycentric[k] * shade_side(c, m.positions[k], m.normals[k], s.materials[0].front);
  expect_near(image.at(16, 16), expected);
}

TEST(RayCaster, FlatLightsTheCentroidWithTheFaceNormal) {
  const Scene s = triangle_scene(LightingModel::blinn_phong, ShadingModel::flat);
  const Image image = render_ray(s, s.settings);
  const auto lights = prepare_lights(s.lights);
  const ShadingContext c = make_shading_context(s, s.settings, lights);
  const Mesh& m = s.meshes[0];
  const Vec3 centroid = (m.positions[0] + m.positions[1] + m.positions[2]) / 3.0f;
  const Vec3 expected = shade_side(c, centroid, face_normal(m, 0), s.materials[0].front);
  expect_near(image.at(16, 16), expected);
  expect_near(image.at(12, 20), expected);  // one colour for the whole triangle
}

TEST(RayCaster, GlFlatTakesTheProvokingLastVertex) {
  const Scene s = triangle_scene(LightingModel::gl, ShadingModel::flat);
  const Image image = render_ray(s, s.settings);
  const auto lights = prepare_lights(s.lights);
  const ShadingContext c = make_shading_context(s, s.settings, lights);
  const Mesh& m = s.meshes[0];
  const Vec3 expected = shade_side(c, m.positions[2], m.normals[2], s.materials[0].front);
  expect_near(image.at(16, 16), expected);
  expect_near(image.at(12, 20), expected);
  // ... which is not what the centroid rule would give.
  const Vec3 centroid_colour =
      shade_side(c, (m.positions[0] + m.positions[1] + m.positions[2]) / 3.0f, face_normal(m, 0), s.materials[0].front);
  EXPECT_GT(glm::length(expected - centroid_colour), 1e-3f);
}

// A plane seen from below is a back face: lit as the front without two_sided, with the flipped normal
// and the back material with it, and gone with cull = back. A mirrored plane seen from above is a
// back face too (its winding runs clockwise on screen).
TEST(RayCaster, BackFacesTwoSidedCullingAndMirroring) {
  Scene s = small_scene(17, 17);
  s.camera.eye = Vec3(0, -3, 0);
  s.camera.target = Vec3(0, 0, 0);
  s.camera.up = Vec3(0, 0, -1);
  s.settings.shading = ShadingModel::phong;
  s.settings.lighting = LightingModel::lambert;
  s.settings.background = Vec3(0.25f, 0.0f, 0.0f);
  const auto material = add_material(s, Vec3(0.8f));
  s.materials[material].back.diffuse = Vec3(0.0f, 0.0f, 0.8f);
  add_object(s, make_plane(Vec2(4.0f)), material);
  add_point_light(s, Vec3(0, -2, 0), 100.0f);  // below: it lights the back side

  const Image one_sided = render_ray(s, s.settings);
  EXPECT_EQ(one_sided.at(8, 8), Vec3(0.0f));  // unflipped normal +Y faces away from the light
  s.settings.two_sided = true;
  const Image two_sided = render_ray(s, s.settings);
  EXPECT_GT(two_sided.at(8, 8).b, 0.1f);
  EXPECT_EQ(two_sided.at(8, 8).r, 0.0f);  // the back material
  s.settings.cull = CullMode::back;
  EXPECT_EQ(render_ray(s, s.settings).at(8, 8), s.settings.background);

  // From above: the plane is a front face; mirrored in x it becomes a back face.
  Scene above = small_scene(17, 17);
  above.camera.eye = Vec3(0, 3, 0);
  above.camera.target = Vec3(0, 0, 0);
  above.camera.up = Vec3(0, 0, -1);
  above.settings.lighting = LightingModel::lambert;
  for (ShadingModel shading : {ShadingModel::flat, ShadingModel::gouraud, ShadingModel::phong}) {
    above.settings.shading = shading;
    above.settings.cull = CullMode::back;
    above.objects.clear();
    above.meshes.clear();
    above.materials.clear();
    above.lights.clear();
    add_object(above, make_plane(Vec2(4.0f), 2, 2), add_material(above, Vec3(0.8f)));
    // Directional: the colour depends on the normal only, not on which triangle (or centroid) a pixel hits.
    above.lights.push_back(Light{DirectionalLight{Vec3(-0.3f, -1.0f, -0.2f), Vec3(1.0f), 2.0f}});
    const Image plain = render_ray(above, above.settings);
    EXPECT_GT(plain.at(8, 8).g, 0.0f);
    above.objects[0].transform = scale(Vec3(-1.0f, 1.0f, 1.0f));
    EXPECT_EQ(render_ray(above, above.settings).at(8, 8), above.settings.background) << "mirrored, culled";
    above.settings.cull = CullMode::none;
    // Not culled, not two-sided: lit as a front face, with the vertex normals still pointing up.
    const Image mirrored = render_ray(above, above.settings);
    expect_near(mirrored.at(8, 8), plain.at(8, 8), 1e-4f);
  }
}

TEST(RayCaster, ClipsToTheNearAndFarPlanes) {
  Scene s = small_scene(9, 9);
  s.camera.eye = Vec3(0, 0, 3);
  s.camera.near = 1.0f;
  s.camera.far = 5.0f;
  s.settings.background = Vec3(0.5f);
  s.settings.ambient = Vec3(1.0f);
  add_object(s, make_plane(Vec2(4.0f)), add_material(s, Vec3(0.0f), Vec3(0.0f), 1.0f, Vec3(0.0f), Vec3(0.3f)),
             rotate(90.0f, Vec3(1, 0, 0)));  // faces +z, at z = 0: distance 3
  EXPECT_EQ(render_ray(s, s.settings).at(4, 4), Vec3(0.3f));
  s.camera.far = 2.5f;
  EXPECT_EQ(render_ray(s, s.settings).at(4, 4), Vec3(0.5f));
  s.camera.far = 5.0f;
  s.camera.near = 3.5f;
  EXPECT_EQ(render_ray(s, s.settings).at(4, 4), Vec3(0.5f));
}

// A sphere, a cube and a floor under two lights.
Scene busy_scene() {
  Scene s = small_scene(61, 47);
  s.camera.eye = Vec3(1.0f, 2.5f, 4.0f);
  s.camera.target = Vec3(0.0f, 0.3f, 0.0f);
  s.settings.ambient = Vec3(0.1f);
  add_object(s, make_plane(Vec2(6.0f), 6, 6), add_material(s, Vec3(0.7f), Vec3(0.1f), 8.0f, Vec3(0.0f), Vec3(0.3f)));
  add_object(s, make_sphere(0.6f, 24, 12), add_material(s, Vec3(0.8f, 0.2f, 0.1f), Vec3(0.5f), 40.0f),
             translate(Vec3(-0.6f, 0.6f, 0.0f)));
  add_object(s, make_cube(0.8f), add_material(s, Vec3(0.1f, 0.3f, 0.8f), Vec3(0.3f), 16.0f),
             translate(Vec3(0.8f, 0.4f, -0.3f)) * rotate(30.0f, Vec3(0, 1, 0)));
  add_point_light(s, Vec3(-2.0f, 4.0f, 3.0f), 600.0f);
  s.lights.push_back(Light{GlLight{Vec4(1.0f, 2.0f, 1.0f, 0.0f), Vec3(0.05f), Vec3(0.4f), Vec3(0.4f)}});
  return s;
}

TEST(RayCaster, SameImageForAnyThreadCount) {
  Scene s = busy_scene();
  s.settings.shadows = true;
  const auto dir = test::output_dir();
  for (ShadingModel shading : {ShadingModel::flat, ShadingModel::gouraud, ShadingModel::phong})
    for (LightingModel lighting : {LightingModel::blinn_phong, LightingModel::gl}) {
      s.settings.shading = shading;
      s.settings.lighting = lighting;
      s.settings.threads = 1;
      const Image one = render_ray(s, s.settings);
      for (int threads : {2, 3}) {
        s.settings.threads = threads;
        EXPECT_TRUE(identical(one, render_ray(s, s.settings)))
            << to_string(shading) << "/" << to_string(lighting) << " with " << threads << " threads";
      }
      save(one, dir, std::string(to_string(lighting)) + "_" + std::string(to_string(shading)));
    }
}

// ---- shadows --------------------------------------------------------------------------------------

// t of the ray's entry into the box [lo, hi], if it enters within (0, t_max) — exact slab test in double.
std::optional<double> box_entry(DVec3 o, DVec3 d, DVec3 lo, DVec3 hi, double t_max) {
  double t0 = 0.0, t1 = t_max;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) {
      if (o[k] < lo[k] || o[k] > hi[k]) return std::nullopt;
      continue;
    }
    double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (t0 > t1) return std::nullopt;
  return t0;
}

// A box floating over a plane under one point light. A floor point q is in the shadow exactly when
// the segment from q to the light meets the box, i.e. when q lies inside the box's silhouette projected
// from the light onto the floor; that set, sampled through each pixel's camera ray, must match the
// pixels the shadow rays darkened — up to pixels on the shadow's outline.
TEST(RayShadows, BoxShadowMatchesTheAnalyticProjection) {
  Scene s = small_scene(96, 72);
  s.camera.eye = Vec3(0.5f, 5.0f, 4.0f);
  s.camera.target = Vec3(0.0f, 0.0f, 0.0f);
  s.camera.fov_y = 50.0f;
  s.settings.lighting = LightingModel::lambert;
  s.settings.shading = ShadingModel::phong;
  add_object(s, make_plane(Vec2(8.0f)), add_material(s, Vec3(0.8f)));
  const Vec3 box_lo(-0.5f, 0.25f, -0.4f), box_hi(0.5f, 1.25f, 0.6f);
  add_object(s, make_cube(1.0f), add_material(s, Vec3(0.5f)), translate(Vec3(0.0f, 0.75f, 0.1f)));
  const Vec3 light(0.9f, 3.0f, -0.6f);
  add_point_light(s, light, 300.0f);

  const Image lit = render_ray(s, s.settings);
  s.settings.shadows = true;
  const Image shadowed = render_ray(s, s.settings);
  const auto dir = test::output_dir();
  save(lit, dir, "no_shadows");
  save(shadowed, dir, "shadows");

  // The analytic classification per pixel: -1 not the floor (box or nothing), 0 lit floor, 1 shadow.
  const int w = s.settings.width, h = s.settings.height;
  std::vector<int> expected(static_cast<std::size_t>(w * h), -1);
  auto classify = [&](float wx, float wy) {
    const Ray r = camera_ray(s.camera, w, h, wx, wy);
    const DVec3 o(r.origin), d(r.direction);
    if (d.y >= 0.0) return -1;
    const double t_floor = -o.y / d.y;
    const DVec3 q = o + t_floor * d;
    if (std::abs(q.x) > 4.0 || std::abs(q.z) > 4.0) return -1;
    if (box_entry(o, d, DVec3(box_lo), DVec3(box_hi), t_floor)) return -1;  // the box hides the floor
    const DVec3 to_light = DVec3(light) - q;
    return box_entry(q, to_light, DVec3(box_lo), DVec3(box_hi), 1.0) ? 1 : 0;
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) expected[static_cast<std::size_t>(y * w + x)] = classify(x + 0.5f, y + 0.5f);

  int shadow_pixels = 0, mismatches = 0, outline = 0, mismatches_off_outline = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int e = expected[static_cast<std::size_t>(y * w + x)];
      // On the outline: the classification changes within half a pixel.
      bool on_outline = false;
      for (float dx : {0.0f, 1.0f})
        for (float dy : {0.0f, 1.0f}) on_outline |= classify(x + dx, y + dy) != e;
      outline += on_outline && e >= 0;
      if (e < 0) continue;
      const bool dark = shadowed.at(x, y).g < 0.5f * lit.at(x, y).g;
      shadow_pixels += e == 1;
      if (dark != (e == 1)) {
        ++mismatches;
        mismatches_off_outline += !on_outline;
      }
    }
  EXPECT_GT(shadow_pixels, 150);
  EXPECT_EQ(mismatches_off_outline, 0);
  EXPECT_LE(mismatches, outline);
  RecordProperty("shadow_pixels", shadow_pixels);
  RecordProperty("mismatches", mismatches);
  std::printf("[ shadow   ] %d shadowed floor pixels, %d mismatches, %d outline pixels\n", shadow_pixels, mismatches, outline);
}

// Where nothing occludes, shadows on and off give the very same image: no surface shadows itself.
// A tilted, subdivided plane near the origin and the same 500 units away (larger coordinates, larger
// rounding), and a flat-shaded sphere (its lit facets see the light above their own plane).
TEST(RayShadows, NoAcneWhereNothingOccludes) {
  for (float far_away : {0.0f, 500.0f}) {
    Scene s = small_scene(64, 48);
    const Vec3 offset(far_away, 0.3f * far_away, -far_away);
    s.camera.eye = offset + Vec3(0.0f, 3.0f, 4.0f);
    s.camera.target = offset;
    s.settings.lighting = LightingModel::blinn_phong;
    add_object(s, make_plane(Vec2(10.0f), 7, 9), add_material(s, Vec3(0.8f), Vec3(0.3f), 10.0f),
               translate(offset) * rotate(17.0f, Vec3(1.0f, 0.2f, 0.3f)));
    add_point_light(s, offset + Vec3(1.0f, 2.0f, 1.0f), 200.0f);
    s.lights.push_back(Light{DirectionalLight{Vec3(-0.3f, -1.0f, -0.2f), Vec3(1.0f), 0.5f}});
    for (ShadingModel shading : {ShadingModel::flat, ShadingModel::gouraud, ShadingModel::phong}) {
      s.settings.shading = shading;
      s.settings.shadows = false;
      const Image off = render_ray(s, s.settings);
      s.settings.shadows = true;
      EXPECT_TRUE(identical(off, render_ray(s, s.settings))) << "plane at " << far_away << ", " << to_string(shading);
    }
  }
  Scene s = small_scene(64, 48);
  s.camera.eye = Vec3(0.0f, 0.5f, 3.0f);
  s.settings.shading = ShadingModel::flat;
  add_object(s, make_sphere(1.0f, 20, 10), add_material(s, Vec3(0.8f)));
  add_point_light(s, Vec3(2.0f, 2.0f, 3.0f), 300.0f);
  s.settings.shadows = false;
  const Image off = render_ray(s, s.settings);
  s.settings.shadows = true;
  EXPECT_TRUE(identical(off, render_ray(s, s.settings))) << "flat sphere";
}

// Inside a closed box, lights outside reach nothing: every pixel is black with shadows on (the
// ambient is 0), while without shadows the walls facing the lights are lit.
TEST(RayShadows, NoLightLeaksIntoAClosedBox) {
  Scene s = small_scene(32, 32);
  s.camera.eye = Vec3(0.1f, -0.2f, 0.3f);
  s.camera.target = Vec3(0.2f, 1.0f, -0.4f);
  s.camera.fov_y = 100.0f;
  s.camera.near = 0.01f;
  s.settings.lighting = LightingModel::phong;
  add_object(s, make_cube(2.0f), add_material(s, Vec3(0.8f), Vec3(0.5f), 10.0f),
             translate(Vec3(0.0f, 0.0f, 0.0f)) * rotate(10.0f, Vec3(1, 1, 0)));
  add_point_light(s, Vec3(0.5f, 3.0f, 0.3f), 500.0f);
  s.lights.push_back(Light{DirectionalLight{Vec3(0.1f, -1.0f, 0.2f), Vec3(1.0f), 1.0f}});
  for (ShadingModel shading : {ShadingModel::flat, ShadingModel::gouraud, ShadingModel::phong}) {
    s.settings.shading = shading;
    s.settings.shadows = false;
    const Image open = render_ray(s, s.settings);
    float brightest = 0.0f;
    for (const Vec3& p : open.pixels) brightest = std::max(brightest, max_component(p));
    EXPECT_GT(brightest, 0.05f) << to_string(shading);
    s.settings.shadows = true;
    const Image closed = render_ray(s, s.settings);
    for (const Vec3& p : closed.pixels) ASSERT_EQ(p, Vec3(0.0f)) << to_string(shading);
  }
}

// A light's ambient term a_l stays where its diffuse and specular are shadowed.
TEST(RayShadows, AmbientOfAShadowedLightRemains) {
  Scene s = small_scene(16, 16);
  s.camera.eye = Vec3(0, 3, 0);
  s.camera.up = Vec3(0, 0, -1);
  s.settings.lighting = LightingModel::gl;
  s.settings.shadows = true;
  add_object(s, make_plane(Vec2(4.0f)), add_material(s, Vec3(0.8f), Vec3(0.0f), 1.0f, Vec3(0.0f), Vec3(0.5f)));
  add_object(s, make_plane(Vec2(8.0f)), add_material(s, Vec3(0.8f)), translate(Vec3(0, 5, 0)));  // above the camera
  s.lights.push_back(Light{GlLight{Vec4(0, 10, 0, 1), Vec3(0.4f), Vec3(1.0f), Vec3(0.0f)}});
  const Image image = render_ray(s, s.settings);
  expect_near(image.at(8, 8), Vec3(0.5f * 0.4f));  // ρa·a_l, no diffuse
}

}  // namespace
