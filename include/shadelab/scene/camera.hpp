// shadelab/scene/camera.hpp — the pinhole camera shared by every back end.
#pragma once

#include "shadelab/core/math.hpp"
#include "shadelab/core/ray.hpp"

namespace shadelab {

enum class Projection { perspective, orthographic };

struct Camera {
  Projection projection_type = Projection::perspective;
  Vec3 eye{0.0f, 1.0f, 5.0f};
  Vec3 target{0.0f};
  Vec3 up{0.0f, 1.0f, 0.0f};
  float fov_y = 45.0f;  // vertical field of view, degrees (perspective)
  float height = 2.0f;  // height of the view volume, world units (orthographic)
  float near = 0.1f;
  float far = 100.0f;

  Mat4 view() const;                         // world -> eye (gluLookAt)
  // eye -> clip, aspect = width/height: gluPerspective, or glOrtho of height × height·aspect.
  Mat4 projection(float aspect) const;
  bool orthographic() const { return projection_type == Projection::orthographic; }
  // The unit view direction, from the eye toward the target.
  Vec3 forward() const { return glm::normalize(target - eye); }
};

// The primary ray through window position (wx, wy) (for an orthographic camera: from the eye's plane,
// parallel to the view direction) — pixel (x, y) is sampled at (x + 0.5, y + 0.5),
// row 0 at the top — of a width × height image; the same pinhole the rasterizer projects through.
Ray camera_ray(const Camera& camera, int width, int height, float wx, float wy);

}  // namespace shadelab
