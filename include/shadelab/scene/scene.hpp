// shadelab/scene/scene.hpp — a validated scene in world space: what loaders make and renderers read.
//
// Plain structs with index handles (no owning pointers): an Object names a mesh and a material by
// index and places the mesh with a model matrix.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shadelab/image/image.hpp"
#include "shadelab/scene/camera.hpp"
#include "shadelab/scene/light.hpp"
#include "shadelab/scene/material.hpp"
#include "shadelab/scene/mesh.hpp"
#include "shadelab/scene/settings.hpp"

namespace shadelab {

struct Object {
  std::uint32_t mesh = 0;
  std::uint32_t material = 0;
  Mat4 transform{1.0f};  // model -> world, P' = T·R·S·P
};

struct Scene {
  std::string name;  // the file or built-in it came from, for messages
  Camera camera;
  RenderSettings settings;
  std::vector<Material> materials;
  std::vector<Light> lights;
  std::vector<Mesh> meshes;
  std::vector<Object> objects;
  std::vector<Image> images;  // images embedded in model files; materials name them "embedded:N"
  std::vector<std::string> warnings;  // things a user should know that did not stop loading
  std::vector<std::string> sources;   // the files it was read from (scene file, model files; textures are in materials)

  std::size_t triangle_count() const;
  // World-space bounds of every object.
  Bounds bounds() const;
};

// Throws InputError (scene.name, "objects[i]") for the first object whose mesh or material index is out of
// range. Every other function of a scene (triangle_count, bounds) and every back end assume they are in
// range: the Renderer checks this first, once.
void validate_object_indices(const Scene& scene);

}  // namespace shadelab
