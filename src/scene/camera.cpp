#include "shadelab/scene/camera.hpp"

#include "shadelab/core/transform.hpp"

namespace shadelab {

Mat4 Camera::view() const { return look_at(eye, target, up); }

Mat4 Camera::projection(float aspect) const { return perspective(fov_y, aspect, near, far); }

Ray camera_ray(const Camera& camera, int width, int height, float wx, float wy) {
  // Window -> NDC (row 0 at the top, so y flips), then through the inverse of projection·view:
  // the ray from the eye through the point on the near plane, exactly where the rasterizer samples.
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const float ndc_x = 2.0f * wx / static_cast<float>(width) - 1.0f;
  const float ndc_y = 1.0f - 2.0f * wy / static_cast<float>(height);
  const float tan_half = std::tan(radians(camera.fov_y) * 0.5f);
  const Vec3 eye_dir(ndc_x * tan_half * aspect, ndc_y * tan_half, -1.0f);
  const Mat4 eye_to_world = glm::inverse(camera.view());
  return Ray{camera.eye, glm::normalize(transform_direction(eye_to_world, eye_dir))};
}

}  // namespace shadelab
