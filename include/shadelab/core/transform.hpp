// shadelab/core/transform.hpp — homogeneous 4x4 transforms in OpenGL's conventions.
//
// Every function returns the same matrix as its OpenGL 1.x namesake (glTranslate, glRotate, glScale,
// gluLookAt, gluPerspective), so a legacy program's matrices carry over unchanged.
#pragma once

#include "shadelab/core/math.hpp"

namespace shadelab {

// T(t): P' = P + t.
Mat4 translate(Vec3 t);
// glRotate(angle, axis): counter-clockwise by `angle_degrees` looking down `axis` toward the origin.
// The axis is normalised; a zero axis is a caller's bug.
Mat4 rotate(float angle_degrees, Vec3 axis);
// S(s): P' = (sx x, sy y, sz z).
Mat4 scale(Vec3 s);
// gluLookAt: world -> eye space, the eye at the origin looking down -z with `up` projected to +y.
Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up);
// gluPerspective: eye -> clip space, z_ndc = -1 at `near` and +1 at `far` (OpenGL's clip conventions).
Mat4 perspective(float fov_y_degrees, float aspect, float near, float far);
// glOrtho: eye -> clip space for an orthographic view volume.
Mat4 orthographic(float left, float right, float bottom, float top, float near, float far);

// The normal matrix N = (M3x3^-1)^T: normals transform by it and are then renormalised.
Mat3 normal_matrix(const Mat4& m);

// M·(p, 1) followed by the homogeneous division (w != 0).
Vec3 transform_point(const Mat4& m, Vec3 p);
// M·(d, 0): translation does not move a direction.
Vec3 transform_direction(const Mat4& m, Vec3 d);
// (x/w, y/w, z/w) for w != 0.
Vec3 homogeneous_divide(Vec4 p);

}  // namespace shadelab
