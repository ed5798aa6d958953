// shadelab/scene/camera.hpp — the pinhole camera shared by every back end.
#pragma once

#include "shadelab/core/math.hpp"
#include "shadelab/core/ray.hpp"

namespace shadelab {

struct Camera {
  Vec3 eye{0.0f, 1.0f, 5.0f};
  Vec3 target{0.0f};
  Vec3 up{0.0f, 1.0f, 0.0f};
  float fov_y = 45.0f;  // vertical field of view, degrees
  float near = 0.1f;
  float far = 100.0f;

  Mat4 view() const;                         // world -> eye (gluLookAt)
  Mat4 projection(float aspect) const;       // eye -> clip (gluPerspective), aspect = width/height
};

// The primary ray through window position (wx, wy) — pixel (x, y) is sampled at (x + 0.5, y + 0.5),
// row 0 at the top — of a width × height image; the same pinhole the rasterizer projects through.
Ray camera_ray(const Camera& camera, int width, int height, float wx, float wy);

}  // namespace shadelab
