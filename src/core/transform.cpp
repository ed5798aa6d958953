#include "shadelab/core/transform.hpp"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace shadelab {

Mat4 translate(Vec3 t) { return glm::translate(Mat4(1.0f), t); }

Mat4 rotate(float angle_degrees, Vec3 axis) {
  return glm::rotate(Mat4(1.0f), radians(angle_degrees), glm::normalize(axis));
}

Mat4 scale(Vec3 s) { return glm::scale(Mat4(1.0f), s); }

Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up) { return glm::lookAtRH(eye, target, up); }

Mat4 perspective(float fov_y_degrees, float aspect, float near, float far) {
  return glm::perspectiveRH_NO(radians(fov_y_degrees), aspect, near, far);
}

Mat4 orthographic(float left, float right, float bottom, float top, float near, float far) {
  return glm::orthoRH_NO(left, right, bottom, top, near, far);
}

Mat3 normal_matrix(const Mat4& m) { return glm::inverseTranspose(Mat3(m)); }

Vec3 transform_point(const Mat4& m, Vec3 p) { return homogeneous_divide(m * Vec4(p, 1.0f)); }

Vec3 transform_direction(const Mat4& m, Vec3 d) { return Vec3(m * Vec4(d, 0.0f)); }

Vec3 homogeneous_divide(Vec4 p) { return Vec3(p) / p.w; }

}  // namespace shadelab
