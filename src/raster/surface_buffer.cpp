#include "shadelab/raster/surface_buffer.hpp"

#include <vector>

#include "shadelab/raster/pipeline.hpp"

namespace shadelab {
namespace {

// Writes the face normal of the triangle that wins the depth test; the normals are looked up by the
// primitive id, numbered across the whole scene (DrawOptions::first_primitive_id).
struct FaceNormalShader {
  static constexpr int varying_count = 1;
  Mat4 model_view_projection{1.0f};
  const std::vector<Vec3>* face_normals = nullptr;

  Vec4 vertex(const VertexInput& in, Varyings<1>& out) const {
    out.set(0, 0.0f);
    return model_view_projection * Vec4(in.position, 1.0f);
  }
  Vec3 fragment(const Varyings<1>&, const FragmentContext& ctx) const { return (*face_normals)[ctx.primitive_id]; }
};

}  // namespace

SurfaceBuffer raster_surface_buffer(const Scene& scene, const RenderSettings& settings) {
  // The winding normal of every triangle in world space, in draw order.
  std::vector<Vec3> face_normals;
  for (const Object& object : scene.objects) {
    const Mesh& mesh = scene.meshes[object.mesh];
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
      Vec3 p[3];
      for (int k = 0; k < 3; ++k)
        p[k] = Vec3(object.transform * Vec4(mesh.positions[mesh.indices[3 * t + static_cast<std::size_t>(k)]], 1.0f));
      const Vec3 cross = glm::cross(p[1] - p[0], p[2] - p[0]);
      const float len = glm::length(cross);
      face_normals.push_back(len > 0.0f ? cross / len : Vec3(0.0f));
    }
  }

  RenderTarget target(settings.width, settings.height, Vec3(0.0f));
  const float aspect = static_cast<float>(settings.width) / static_cast<float>(settings.height);
  const Mat4 view_projection = scene.camera.projection(aspect) * scene.camera.view();
  DrawOptions options;
  options.cull = settings.cull;
  options.threads = settings.threads;
  for (const Object& object : scene.objects) {
    const Mesh& mesh = scene.meshes[object.mesh];
    const FaceNormalShader shader{view_projection * object.transform, &face_normals};
    draw(shader, MeshView{mesh.positions, {}, {}, mesh.indices}, target, options);
    options.first_primitive_id += static_cast<std::uint32_t>(mesh.triangle_count());
  }

  // Window depth back to eye-space depth: z_win = (z_ndc + 1)/2 with z_ndc = (f + n)/(f − n) − 2fn/((f − n)z)
  // under gluPerspective, and z_ndc = (2z − f − n)/(f − n) under glOrtho.
  const bool perspective = !scene.camera.orthographic();
  const float n = scene.camera.near, f = scene.camera.far;
  SurfaceBuffer out;
  out.width = settings.width;
  out.height = settings.height;
  out.perspective = perspective;
  out.depth = std::move(target.depth);  // converted in place: no second buffer to fault in
  for (float& z : out.depth) {
    const float z_win = z;
    z = !(z_win < 1.0f) ? 0.0f : perspective ? f * n / (f - z_win * (f - n)) : n + z_win * (f - n);
  }
  out.normal = std::move(target.colour.pixels);
  return out;
}

}  // namespace shadelab
