#include "shadelab/raster/raster.hpp"

#include <array>
#include <optional>
#include <vector>
#include <string>

#include "shadelab/core/error.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/raster/pipeline.hpp"
#include "shadelab/raster/probe.hpp"
#include "shadelab/raster/shaders.hpp"
#include "shadelab/raster/shadowed_shaders.hpp"
#include "shadelab/raster/textured_shaders.hpp"
#include "shadelab/shading/lighting.hpp"
#include "shadelab/shading/shade_batch.hpp"
#include "shadelab/shading/surface.hpp"

namespace shadelab {

ObjectUniforms make_object_uniforms(const Mat4& view_projection, const Mat4& model, const ShadingContext& context,
                                    const Material& material) {
  ObjectUniforms u;
  u.model_view_projection = view_projection * model;
  u.model = model;
  u.normal_matrix = normal_matrix(model);
  u.handedness = glm::determinant(Mat3(model)) < 0.0f ? -1.0f : 1.0f;
  u.context = &context;
  u.material = &material;
  return u;
}

namespace {

// Each interpolated normal of the batch renormalised as fragment() does, and flipped for the back side.
void orient_normals(FragmentBatch<6>& batch, bool back) {
  auto& v = batch.varying;
  for (std::size_t k = 0; k < batch.count; ++k) {
    const Vec3 normal = safe_normalize(Vec3(v[3][k], v[4][k], v[5][k]));
    const Vec3 lit = back ? -normal : normal;
    v[3][k] = lit.x, v[4][k] = lit.y, v[5][k] = lit.z;
  }
}

// One shade_batch() over the batch's oriented points with the chosen side of the material (visibilities
// lights × N, light-major, or none).
void shade_oriented(const ObjectUniforms& u, FragmentBatch<6>& batch, bool back, std::span<const float> visibility = {}) {
  const std::size_t n = batch.count;
  auto& v = batch.varying;
  ShadingContext context = *u.context;
  context.two_sided = false;  // the side is chosen by the caller, and the normal flipped
  const auto span = [n](std::vector<float>& a) { return std::span<float>(a.data(), n); };
  const PointBatch points{span(v[0]), span(v[1]), span(v[2]), span(v[3]), span(v[4]), span(v[5]), {}};
  shade_batch(context, points, colours_of(back ? u.material->back : u.material->front),
              ColourBatch{span(batch.r), span(batch.g), span(batch.b)}, visibility);
}

}  // namespace

// shade() for a batch: the side by facing (the back side, normal flipped, only with two-sided lighting).
void PhongShader::fragment_batch(FragmentBatch<6>& batch, bool front_facing) const {
  const bool back = !front_facing && u.context->two_sided;
  orient_normals(batch, back);
  shade_oriented(u, batch, back);
}

// The tile loop (tile.hpp) takes the batched fragment stage of both Phong shaders, and the vertex stage
// (vertex.hpp) Gouraud's batched vertex stage.
static_assert(BatchFragmentShader<PhongShader> && BatchFragmentShader<ShadowedPhongShader>);

// fragment() for a batch: the normals oriented as PhongShader::fragment_batch() does, each pixel's light
// visibilities (lights × N, light-major; 1 for the lights past the shadowed ones), then one shade_batch() —
// without visibilities where no pixel of the batch is shadowed.
void ShadowedPhongShader::fragment_batch(FragmentBatch<6>& batch, bool front_facing, const Face& face) const {
  const std::size_t n = batch.count;
  const auto& v = batch.varying;
  const bool back = !front_facing && phong.u.context->two_sided;
  orient_normals(batch, back);
  const std::size_t lights = phong.u.context->lights.size();
  thread_local std::vector<float> visibility;
  visibility.assign(lights * n, 1.0f);
  bool any_shadowed = false;
  LightVisibility at;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 lit_normal(v[3][k], v[4][k], v[5][k]);
    if (!at.compute(*phong.u.context, *maps, Vec3(v[0][k], v[1][k], v[2][k]), face.geometric_normal, &lit_normal,
                    &face.smooth))
      continue;
    any_shadowed = true;
    for (std::size_t i = 0; i < at.count && i < lights; ++i) visibility[i * n + k] = at.value[i];
  }
  shade_oriented(phong.u, batch, back, any_shadowed ? std::span<const float>(visibility) : std::span<const float>());
}

// vertex() for a chunk: world positions and normals into arrays, then the front colours, and with
// two-sided lighting the back colours (normals flipped, the back side), each through shade_batch().
void GouraudShader::vertex_batch(std::span<const VertexInput> in, std::span<Varyings<6>> out,
                                 std::span<Vec4> clip) const {
  const std::size_t n = in.size();
  thread_local std::array<std::vector<float>, 9> scratch;  // px py pz nx ny nz r g b, reused
  for (auto& v : scratch) v.resize(n);
  const auto a = [](std::vector<float>& v, std::size_t count) { return std::span<float>(v.data(), count); };
  const std::array<std::span<float>, 9> arrays{a(scratch[0], n), a(scratch[1], n), a(scratch[2], n), a(scratch[3], n),
                                               a(scratch[4], n), a(scratch[5], n), a(scratch[6], n), a(scratch[7], n),
                                               a(scratch[8], n)};
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 world = Vec3(u.model * Vec4(in[k].position, 1.0f));
    const Vec3 normal = safe_normalize(u.normal_matrix * in[k].normal);
    arrays[0][k] = world.x, arrays[1][k] = world.y, arrays[2][k] = world.z;
    arrays[3][k] = normal.x, arrays[4][k] = normal.y, arrays[5][k] = normal.z;
    clip[k] = u.model_view_projection * Vec4(in[k].position, 1.0f);
  }
  ShadingContext context = *u.context;
  context.two_sided = false;  // the side is chosen here
  const PointBatch points{arrays[0], arrays[1], arrays[2], arrays[3], arrays[4], arrays[5], {}};
  const ColourBatch colours{arrays[6], arrays[7], arrays[8]};
  shade_batch(context, points, colours_of(u.material->front), colours);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 front(arrays[6][k], arrays[7][k], arrays[8][k]);
    out[k].set(0, front);
    out[k].set(3, front);  // without two-sided lighting a back face is lit exactly like a front face
  }
  if (!u.context->two_sided) return;
  for (std::size_t k = 0; k < n; ++k) arrays[3][k] = -arrays[3][k], arrays[4][k] = -arrays[4][k], arrays[5][k] = -arrays[5][k];
  shade_batch(context, points, colours_of(u.material->back), colours);
  for (std::size_t k = 0; k < n; ++k) out[k].set(3, Vec3(arrays[6][k], arrays[7][k], arrays[8][k]));
}

namespace {

// The built-in shader for the settings' shading model (and, for flat, lighting model), handed to `run`; with
// shadow maps, its shadowed twin (shadowed_shaders.hpp).
template <class Run>
void with_object_shader(const ObjectUniforms& u, const RenderSettings& settings, const ShadowMaps* maps, Run&& run) {
  if (maps) {
    switch (settings.shading) {
      case ShadingModel::flat:
        if (is_opengl_model(settings.lighting)) run(ShadowedGlFlatShader{GouraudShader{u}, maps});
        else run(ShadowedFlatShader{FlatShader{u}, maps});
        return;
      case ShadingModel::gouraud: run(ShadowedGouraudShader{GouraudShader{u}, maps}); return;
      case ShadingModel::phong: run(ShadowedPhongShader{PhongShader{u}, maps}); return;
    }
  }
  switch (settings.shading) {
    case ShadingModel::flat:
      if (is_opengl_model(settings.lighting)) run(GlFlatShader{GouraudShader{u}});
      else run(FlatShader{u});
      return;
    case ShadingModel::gouraud: run(GouraudShader{u}); return;
    case ShadingModel::phong: run(PhongShader{u}); return;
  }
}

// An object with maps or vertex colours: the textured shaders (textured_shaders.hpp), shadows or not.
template <class Run>
void with_textured_object_shader(const ObjectUniforms& u, const TextureUniforms& t, const RenderSettings& settings,
                                 Run&& run) {
  switch (settings.shading) {
    case ShadingModel::flat:
      if (is_opengl_model(settings.lighting)) run(TexturedGouraudShader{u, t, true});
      else run(TexturedFlatShader{u, t});
      return;
    case ShadingModel::gouraud: run(TexturedGouraudShader{u, t, false}); return;
    case ShadingModel::phong: run(TexturedPhongShader{u, t}); return;
  }
}

}  // namespace

Image render_raster(const Scene& scene, const RenderSettings& settings, const ShadowMapOptions& shadow_options) {
  // Every texture is read before the first pixel: a bad file fails the render up front.
  return render_raster(scene, settings, load_textures(scene), shadow_options);
}

namespace {

// Object indices in range (and, with shadows, every mesh sound: the maps draw each before any is drawn here).
void validate_objects(const Scene& scene, bool check_meshes) {
  validate_object_indices(scene);
  if (check_meshes)
    for (const Object& object : scene.objects)
      validate_mesh_view(MeshView{scene.meshes[object.mesh].positions, {}, {}, scene.meshes[object.mesh].indices});
}

}  // namespace

ShadowMaps build_scene_shadow_maps(const Scene& scene, int threads, const ShadowMapOptions& shadow_options) {
  validate_objects(scene, true);
  return build_shadow_maps(scene, prepare_lights(scene.lights), threads, shadow_options);
}

Image render_raster(const Scene& scene, const RenderSettings& settings, const TextureSet& textures,
                    const ShadowMapOptions& shadow_options) {
  // Shadow maps first: every object may shadow every other.
  std::optional<ShadowMaps> maps;
  if (settings.shadows) maps = build_scene_shadow_maps(scene, settings.threads, shadow_options);
  return render_raster(scene, settings, textures, maps ? &*maps : nullptr);
}

namespace {

// Every object of `scene` drawn into `target`, each with `wrap(shader)` of its built-in shader (the shader
// itself for a render, a ProbeShader for probe_raster): one loop, so the probe sees the render's draws.
template <class Wrap>
void draw_scene(const Scene& scene, const RenderSettings& settings, const TextureSet& textures, const ShadowMaps* maps,
                RenderTarget& target, Wrap&& wrap) {
  validate_objects(scene, false);
  if (!settings.shadows) maps = nullptr;
  const float aspect = static_cast<float>(settings.width) / static_cast<float>(settings.height);
  const Mat4 view_projection = scene.camera.projection(aspect) * scene.camera.view();
  const std::vector<ShadingLight> lights = prepare_lights(scene.lights);
  const ShadingContext context = make_shading_context(scene, settings, lights);

  DrawOptions options;
  options.cull = settings.cull;
  options.threads = settings.threads;
  for (const Object& object : scene.objects) {
    const Mesh& mesh = scene.meshes[object.mesh];
    const MaterialTextures& object_textures = textures.of(object.material);
    const bool textured = needs_texturing(object_textures, mesh);
    // A mesh without normals gets smooth ones here rather than shading as NaN; a normal-mapped one
    // without tangents gets them too (Phong shading is the only one that reads them).
    const bool wants_tangents = textured && settings.shading == ShadingModel::phong && object_textures.needs_tangents() &&
                                mesh.tangents.size() != mesh.positions.size() && mesh.uvs.size() == mesh.positions.size();
    std::optional<Mesh> completed;
    if (mesh.normals.size() != mesh.positions.size() || wants_tangents) {
      completed = mesh;
      if (completed->normals.size() != completed->positions.size()) compute_smooth_normals(*completed);
      if (wants_tangents) compute_tangents(*completed);
    }
    const ObjectUniforms u =
        make_object_uniforms(view_projection, object.transform, context, scene.materials[object.material]);
    const MeshView view = view_of(completed ? *completed : mesh);
    const auto run = [&](const auto& shader) { draw(wrap(shader), view, target, options); };
    if (textured) {
      const TextureUniforms t{&object_textures, maps, settings.width, settings.height};
      with_textured_object_shader(u, t, settings, run);
    } else {
      with_object_shader(u, settings, maps, run);
    }
    options.first_primitive_id += static_cast<std::uint32_t>(mesh.triangle_count());
  }
}

}  // namespace

Image render_raster(const Scene& scene, const RenderSettings& settings, const TextureSet& textures,
                    const ShadowMaps* maps) {
  // Depth is cleared tile by tile as triangles reach it (target.hpp): nothing reads it after the draws
  // but the coverage below, so the tiles no triangle touched are cleared only for that.
  RenderTarget target = RenderTarget::with_deferred_depth_clear(settings.width, settings.height, settings.background);
  draw_scene(scene, settings, textures, maps, target, [](const auto& shader) -> const auto& { return shader; });
  // Coverage for a transparent picture: drawn where a fragment passed the depth test (cleared to 1, GL_LESS).
  if (settings.transparent) {
    target.finish_depth_clear(settings.threads);
    target.colour.alpha.resize(target.depth.size());
    for (std::size_t i = 0; i < target.depth.size(); ++i) target.colour.alpha[i] = target.depth[i] < 1.0f ? 1.0f : 0.0f;
  }
  return std::move(target.colour);
}

std::vector<FragmentRecord> probe_raster(const Scene& scene, const RenderSettings& settings, const TextureSet& textures,
                                         const ShadowMaps* maps, std::span<const PixelCoord> pixels) {
  ProbeTargets targets(settings.width, settings.height, pixels);
  RenderTarget target = RenderTarget::with_deferred_depth_clear(settings.width, settings.height, settings.background);
  draw_scene(scene, settings, textures, maps, target, [&](const auto& shader) {
    return ProbeShader<std::remove_cvref_t<decltype(shader)>>{&shader, &targets};
  });
  targets.finish();
  return std::move(targets.records);
}

}  // namespace shadelab
