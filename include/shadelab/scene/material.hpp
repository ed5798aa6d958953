// shadelab/scene/material.hpp — OpenGL/MTL-style materials, front and back.
#pragma once

#include <string>

#include "shadelab/core/math.hpp"

namespace shadelab {

// How texture coordinates outside [0,1] map into a texture (OpenGL's GL_REPEAT, GL_CLAMP_TO_EDGE,
// GL_MIRRORED_REPEAT). A scene material's "wrap" key; every map of that material side uses it.
enum class TextureWrap { repeat, clamp, mirror };

// One side of a material. Defaults are OpenGL's glMaterial defaults.
struct SurfaceMaterial {
  Vec3 ambient{0.2f};   // ρa
  Vec3 diffuse{0.8f};   // ρd
  Vec3 specular{0.0f};  // ρs
  Vec3 emission{0.0f};  // Le
  float shininess = 0.0f;  // Phong exponent n
  std::string diffuse_map;  // paths, resolved against the scene file; empty = none
  std::string bump_map;
  float bump_scale = 1.0f;
  std::string normal_map;
  TextureWrap wrap = TextureWrap::repeat;
};

struct Material {
  std::string name;
  SurfaceMaterial front;
  SurfaceMaterial back;  // starts as a copy of `front`; a scene's "back" overrides fields of it
};

}  // namespace shadelab
