#include "shadelab/raster/raster.hpp"

#include <optional>
#include <string>

#include "shadelab/core/error.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/raster/pipeline.hpp"
#include "shadelab/raster/shaders.hpp"
#include "shadelab/raster/shadowed_shaders.hpp"
#include "shadelab/shading/lighting.hpp"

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

// The built-in shader for the settings' shading model (and, for flat, lighting model), drawn; with shadow
// maps, its shadowed twin (shadowed_shaders.hpp).
void draw_object(const ObjectUniforms& u, const RenderSettings& settings, const MeshView& mesh, RenderTarget& target,
                 const DrawOptions& options, const ShadowMaps* maps) {
  if (maps) {
    switch (settings.shading) {
      case ShadingModel::flat:
        if (settings.lighting == LightingModel::gl)
          draw(ShadowedGlFlatShader{GouraudShader{u}, maps}, mesh, target, options);
        else draw(ShadowedFlatShader{FlatShader{u}, maps}, mesh, target, options);
        return;
      case ShadingModel::gouraud: draw(ShadowedGouraudShader{GouraudShader{u}, maps}, mesh, target, options); return;
      case ShadingModel::phong: draw(ShadowedPhongShader{PhongShader{u}, maps}, mesh, target, options); return;
    }
  }
  switch (settings.shading) {
    case ShadingModel::flat:
      if (settings.lighting == LightingModel::gl) draw(GlFlatShader{GouraudShader{u}}, mesh, target, options);
      else draw(FlatShader{u}, mesh, target, options);
      return;
    case ShadingModel::gouraud: draw(GouraudShader{u}, mesh, target, options); return;
    case ShadingModel::phong: draw(PhongShader{u}, mesh, target, options); return;
  }
}

}  // namespace

Image render_raster(const Scene& scene, const RenderSettings& settings, const ShadowMapOptions& shadow_options) {
  RenderTarget target(settings.width, settings.height, settings.background);
  const float aspect = static_cast<float>(settings.width) / static_cast<float>(settings.height);
  const Mat4 view_projection = scene.camera.projection(aspect) * scene.camera.view();
  const std::vector<ShadingLight> lights = prepare_lights(scene.lights);
  const ShadingContext context = make_shading_context(scene, settings, lights);

  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& object = scene.objects[i];
    const std::string where = "objects[" + std::to_string(i) + "]";
    if (object.mesh >= scene.meshes.size())
      throw InputError(scene.name, where, "mesh index " + std::to_string(object.mesh) + " is out of range");
    if (object.material >= scene.materials.size())
      throw InputError(scene.name, where, "material index " + std::to_string(object.material) + " is out of range");
    // The shadow maps draw every mesh before any is drawn here, so each must be sound first.
    if (settings.shadows) validate_mesh_view(MeshView{scene.meshes[object.mesh].positions, {}, {}, scene.meshes[object.mesh].indices});
  }
  // Shadow maps first: every object may shadow every other.
  std::optional<ShadowMaps> maps;
  if (settings.shadows) maps = build_shadow_maps(scene, lights, settings.threads, shadow_options);

  DrawOptions options;
  options.cull = settings.cull;
  options.threads = settings.threads;
  for (const Object& object : scene.objects) {
    const Mesh& mesh = scene.meshes[object.mesh];
    // A mesh without normals gets smooth ones here rather than shading as NaN.
    std::optional<Mesh> with_normals;
    if (mesh.normals.size() != mesh.positions.size()) {
      with_normals = mesh;
      compute_smooth_normals(*with_normals);
    }
    const ObjectUniforms u =
        make_object_uniforms(view_projection, object.transform, context, scene.materials[object.material]);
    draw_object(u, settings, view_of(with_normals ? *with_normals : mesh), target, options, maps ? &*maps : nullptr);
    options.first_primitive_id += static_cast<std::uint32_t>(mesh.triangle_count());
  }
  return std::move(target.colour);
}

}  // namespace shadelab
