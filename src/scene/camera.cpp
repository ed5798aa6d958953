#include "shadelab/scene/camera.hpp"

#include "shadelab/core/transform.hpp"

namespace shadelab {

Mat4 Camera::view() const { return look_at(eye, target, up); }

Mat4 Camera::projection(float aspect) const {
  if (orthographic()) {
    const float half_h = 0.5f * height, half_w = half_h * aspect;
    return shadelab::orthographic(-half_w, half_w, -half_h, half_h, near, far);
  }
  return perspective(fov_y, aspect, near, far);
}

Ray camera_ray(const Camera& camera, int width, int height, float wx, float wy) {
  // Window -> NDC (row 0 at the top, so y flips), then through the inverse of projection·view:
  // the ray from the eye through the point on the near plane, exactly where the rasterizer samples.
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const float ndc_x = 2.0f * wx / static_cast<float>(width) - 1.0f;
  const float ndc_y = 1.0f - 2.0f * wy / static_cast<float>(height);
  const Mat4 eye_to_world = glm::inverse(camera.view());
  if (camera.orthographic()) {
    // Every ray runs along −z in eye space, from the point (x, y) of the eye's plane.
    const Vec3 offset(ndc_x * 0.5f * camera.height * aspect, ndc_y * 0.5f * camera.height, 0.0f);
    return Ray{transform_point(eye_to_world, offset), camera.forward()};
  }
  const float tan_half = std::tan(radians(camera.fov_y) * 0.5f);
  const Vec3 eye_dir(ndc_x * tan_half * aspect, ndc_y * tan_half, -1.0f);
  return Ray{camera.eye, glm::normalize(transform_direction(eye_to_world, eye_dir))};
}

}  // namespace shadelab
