// shadelab/core/math.hpp — vectors, matrices and the conventions every module shares.
//
// Conventions, stated once:
//  * column vectors, column-major 4x4 matrices, exactly as OpenGL and GLM (M[3] is the translation
//    column); P' = M * P;
//  * right-handed world; the camera looks down -z in eye space;
//  * positions have w = 1, directions w = 0; normals transform by the inverse transpose;
//  * angles are degrees where a user types them (scene files, the CLI) and radians inside.
//
// GLM supplies the types; this header adds the few names shadelab uses everywhere.
#pragma once

#include <cmath>
#include <limits>

#include <glm/glm.hpp>

namespace shadelab {

using Vec2 = glm::vec2;
using Vec3 = glm::vec3;
using Vec4 = glm::vec4;
using Mat3 = glm::mat3;
using Mat4 = glm::mat4;
using DVec3 = glm::dvec3;

inline constexpr float kPi = 3.14159265358979323846f;
inline constexpr double kPiD = 3.14159265358979323846;

constexpr float radians(float degrees) { return degrees * (kPi / 180.0f); }
constexpr float degrees(float radians) { return radians * (180.0f / kPi); }

inline float max_component(Vec3 v) { return glm::max(v.x, glm::max(v.y, v.z)); }

// All three components finite (no NaN, no infinity).
inline bool is_finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace shadelab
