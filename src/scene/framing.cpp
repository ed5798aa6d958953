// src/scene/framing.cpp — a camera and lights for a scene nobody set up: frame_camera (the model
// filling the picture from a chosen direction), the named views, and scene_from_model (a model file
// dropped on the renderer, lit by its own lights at a visible exposure, or by a three-point rig when
// it brings none).
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "shadelab/core/error.hpp"
#include "shadelab/core/transform.hpp"
#include "shadelab/scene/load.hpp"

namespace shadelab {
namespace {

constexpr double kDegrees = kPiD / 180.0;

struct Sphere {
  DVec3 center{0.0};
  double radius = 0.0;
};

// The world bounds' centre and the farthest vertex from it: tighter than the box's half-diagonal.
Sphere world_bounding_sphere(const Scene& scene) {
  const Bounds box = scene.bounds();
  Sphere s;
  if (box.empty()) return s;
  s.center = DVec3(box.center());
  for (const Object& o : scene.objects)
    for (const Vec3& p : scene.meshes[o.mesh].positions)
      s.radius = std::max(s.radius, glm::length(DVec3(transform_point(o.transform, p)) - s.center));
  return s;
}

// A point light whose power gives radiance `radiance` on a white-ish (ρd = 0.8) surface it faces at
// distance d: from L = (ρd/π)·Φ/(4πd²), Φ = L·4π²d²/ρd.
PointLight rig_light(DVec3 position, DVec3 subject, double radiance, Vec3 color) {
  constexpr double kAlbedo = 0.8;
  const double d2 = glm::dot(position - subject, position - subject);
  return PointLight{Vec3(position), static_cast<float>(radiance * 4.0 * kPiD * kPiD * d2 / kAlbedo), color};
}

// A world-space vertex in the view frame: u along the picture's right, v along its up, w toward the eye.
struct FramePoint {
  double u = 0.0, v = 0.0, w = 0.0;
};

// Calls visit(FramePoint) for every finite vertex of every object.
template <class Visit>
void for_each_vertex(const Scene& scene, const ViewFrame& f, Visit&& visit) {
  for (const Object& o : scene.objects) {
    if (o.mesh >= scene.meshes.size()) continue;
    const glm::dmat4 model(o.transform);
    for (const Vec3& p : scene.meshes[o.mesh].positions) {
      const DVec3 q(model * glm::dvec4(DVec3(p), 1.0));
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) continue;
      visit(FramePoint{glm::dot(q, f.right), glm::dot(q, f.up), glm::dot(q, f.to_eye)});
    }
  }
}

// The perspective fit along one picture axis. A vertex (x, w) lies inside the margin from an eye at
// (e, e_w) when |x − e| ≤ k·(e_w − w), k = fill·tan(half-angle): e ≥ x + k·w − k·e_w and
// e ≤ x − k·w + k·e_w for every vertex. With A = max(x + k·w) and B = min(x − k·w) an e exists once
// e_w ≥ (A − B)/2k, and then e may lie anywhere in [A − k·e_w, B + k·e_w].
struct AxisFit {
  double k = 1.0;
  double a = -std::numeric_limits<double>::infinity(), b = std::numeric_limits<double>::infinity();
  void add(double x, double w) {
    a = std::max(a, x + k * w);
    b = std::min(b, x - k * w);
  }
  double closest_eye() const { return (a - b) / (2.0 * k); }
};

// The eye offset e in [lo, hi] that centres the projected extent along one axis: the NDC of the
// outermost vertices, max (x − e)/d and min (x − e)/d, balance. Their sum falls as e grows, so bisect.
// The centred offset minimises the larger |NDC|, so it lies in the feasible [lo, hi] when that is
// not empty; clamping to it keeps every vertex in frame even when `points` is a subsample.
double centred_offset(const std::vector<FramePoint>& points, double FramePoint::*axis, double eye_w, double lo,
                      double hi) {
  if (!(hi > lo)) return 0.5 * (lo + hi);
  auto balance = [&](double e) {
    double most = -std::numeric_limits<double>::infinity(), least = std::numeric_limits<double>::infinity();
    for (const FramePoint& p : points) {
      const double ndc = (p.*axis - e) / (eye_w - p.w);
      most = std::max(most, ndc);
      least = std::min(least, ndc);
    }
    return most + least;
  };
  for (int i = 0; i < 60 && hi - lo > 1e-12 * (std::abs(lo) + std::abs(hi)); ++i) {
    const double mid = 0.5 * (lo + hi);
    (balance(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The centring bisection visits every stored point ~60 times; beyond this many, a regular subsample.
constexpr std::size_t kMaxCentringPoints = 1u << 20;

}  // namespace

std::optional<ViewDirection> named_view(std::string_view name) {
  if (name == "front") return ViewDirection{0.0, 0.0};
  if (name == "back") return ViewDirection{180.0, 0.0};
  if (name == "right") return ViewDirection{90.0, 0.0};
  if (name == "left") return ViewDirection{-90.0, 0.0};
  if (name == "top") return ViewDirection{0.0, 90.0};
  if (name == "bottom") return ViewDirection{0.0, -90.0};
  if (name == "iso") return ViewDirection{45.0, std::atan(1.0 / std::sqrt(2.0)) / kDegrees};
  return std::nullopt;
}

std::string_view named_view_list() { return "front, back, left, right, top, bottom, iso"; }

ViewFrame view_frame(const ViewDirection& direction) {
  const double az = direction.azimuth * kDegrees, el = std::clamp(direction.elevation, -90.0, 90.0) * kDegrees;
  ViewFrame f;
  f.to_eye = DVec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
  // The right axis depends on the azimuth alone, so straight up and down are no special case.
  f.right = DVec3(std::cos(az), 0.0, -std::sin(az));
  f.up = glm::normalize(glm::cross(f.to_eye, f.right));
  return f;
}

void frame_camera(Scene& scene, const ViewDirection& direction, std::optional<double> aspect_override) {
  const ViewFrame f = view_frame(direction);
  Camera& camera = scene.camera;
  const double aspect =
      aspect_override.value_or(static_cast<double>(scene.settings.width) / std::max(scene.settings.height, 1));

  // One pass over the vertices: their extent in the view frame and, for perspective, the fit's bounds.
  const double tan_v = std::tan(0.5 * static_cast<double>(radians(camera.fov_y)));
  AxisFit fit_u{kFramingFill * tan_v * aspect}, fit_v{kFramingFill * tan_v};
  FramePoint lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                std::numeric_limits<double>::infinity()};
  FramePoint hi{-lo.u, -lo.v, -lo.w};
  std::size_t count = 0;
  for_each_vertex(scene, f, [&](const FramePoint& p) {
    fit_u.add(p.u, p.w);
    fit_v.add(p.v, p.w);
    lo = FramePoint{std::min(lo.u, p.u), std::min(lo.v, p.v), std::min(lo.w, p.w)};
    hi = FramePoint{std::max(hi.u, p.u), std::max(hi.v, p.v), std::max(hi.w, p.w)};
    ++count;
  });
  if (count == 0) return;  // nothing to frame
  const double depth = hi.w - lo.w;
  double size = std::max({hi.u - lo.u, hi.v - lo.v, depth});
  if (!(size > 0.0)) size = 1.0;  // a single point: any scale

  double eye_u = 0.5 * (lo.u + hi.u), eye_v = 0.5 * (lo.v + hi.v), eye_w = 0.0;
  if (camera.orthographic()) {
    // Parallel projection: the extent's centre and the height that fits the tighter axis.
    camera.height = static_cast<float>(std::max({hi.v - lo.v, (hi.u - lo.u) / aspect, 1e-6 * size}) / kFramingFill);
    eye_w = hi.w + 0.5 * std::max(depth, static_cast<double>(camera.height));
  } else {
    // The closest eye from which both axes fit; a point or an edge-on line keeps a little distance.
    eye_w = std::max({fit_u.closest_eye(), fit_v.closest_eye(), hi.w + 1e-3 * size});
    // Centre each axis (the tight one is centred already: its interval is one point).
    std::vector<FramePoint> points;
    const std::size_t stride = (count + kMaxCentringPoints - 1) / kMaxCentringPoints;
    points.reserve(count / stride + 1);
    std::size_t i = 0;
    for_each_vertex(scene, f, [&](const FramePoint& p) {
      if (i++ % stride == 0) points.push_back(p);
    });
    eye_u = centred_offset(points, &FramePoint::u, eye_w, fit_u.a - fit_u.k * eye_w, fit_u.b + fit_u.k * eye_w);
    eye_v = centred_offset(points, &FramePoint::v, eye_w, fit_v.a - fit_v.k * eye_w, fit_v.b + fit_v.k * eye_w);
  }
  const DVec3 lateral = eye_u * f.right + eye_v * f.up;
  camera.eye = Vec3(lateral + eye_w * f.to_eye);
  camera.target = Vec3(lateral + 0.5 * (lo.w + hi.w) * f.to_eye);
  camera.up = Vec3(f.up);
  // Depth precision wants near and far hugging the model; a little slack keeps the extreme
  // vertices clear of the planes after float rounding.
  const double nearest = eye_w - hi.w, farthest = eye_w - lo.w;
  const double slack = 0.02 * (farthest - nearest) + 0.01 * nearest + 1e-6 * size;
  camera.near = static_cast<float>(std::max(nearest - slack, 0.5 * nearest));
  camera.far = static_cast<float>(farthest + slack);
}

namespace {

// The radiance the default rig's key light gives; a file's lights are scaled to about this.
constexpr double kTargetRadiance = 0.75;

// Radiance on a ρd = 0.8 surface at the model's centre facing each light, summed: L = (ρd/π)·E.
double estimated_radiance(const std::vector<Light>& lights, const Sphere& sphere) {
  constexpr double kAlbedo = 0.8;
  double irradiance = 0.0;
  for (const Light& light : lights) {
    if (!light.enabled) continue;
    if (const auto* d = std::get_if<DirectionalLight>(&light.source)) {
      irradiance += d->intensity * max_component(d->color);
      continue;
    }
    DVec3 position;
    double intensity = 0.0;  // I = Φ/4π
    if (const auto* p = std::get_if<PointLight>(&light.source)) {
      position = DVec3(p->position);
      intensity = p->power * max_component(p->color) / (4.0 * kPiD);
    } else if (const auto* sp = std::get_if<SpotLight>(&light.source)) {
      position = DVec3(sp->position);
      const DVec3 to_center = sphere.center - position;
      const double len = glm::length(to_center);
      // A spot that misses the model's centre still lights its side: count it when the model is in the cone.
      const double cos_angle = len > 0.0 ? glm::dot(to_center / len, glm::normalize(DVec3(sp->direction))) : 1.0;
      const double cone = std::cos(std::min(90.0, sp->cutoff + std::asin(std::min(1.0, sphere.radius / std::max(len, 1e-30))) * 180.0 / kPiD) * kPiD / 180.0);
      if (cos_angle >= cone) intensity = sp->power * max_component(sp->color) / (4.0 * kPiD);
    } else {
      continue;  // GL lights do not come from model files
    }
    const double d = std::max(glm::length(position - sphere.center), 0.5 * sphere.radius);
    irradiance += intensity / (d * d);
  }
  return kAlbedo / kPiD * irradiance;
}

void scale_light(Light& light, float k) {
  std::visit([k](auto& s) {
    using T = std::decay_t<decltype(s)>;
    if constexpr (std::is_same_v<T, PointLight> || std::is_same_v<T, SpotLight>) s.power *= k;
    else if constexpr (std::is_same_v<T, DirectionalLight>) s.intensity *= k;
  }, light.source);
}

// The rig's orthonormal frame: `back` from the model's centre toward the eye, `right` the picture's
// right made perpendicular to it (Gram–Schmidt: r − (r·b)b), `up` = back × right. Taking the
// picture's right rather than +Y × back keeps the frame defined when the camera looks straight
// down or up (there +Y × back vanishes); elsewhere the two agree to within the framing's off-centre
// shift, since the picture's right is horizontal.
struct RigFrame {
  DVec3 right, up, back;
};

RigFrame rig_frame(const Camera& camera, DVec3 center) {
  const DVec3 eye(camera.eye), forward = DVec3(camera.target) - eye;
  RigFrame f;
  f.back = eye - center;
  if (!(glm::length(f.back) > 0.0)) f.back = -forward;  // the eye at the centre: behind the camera
  if (!(glm::length(f.back) > 0.0)) f.back = DVec3(0.0, 0.0, 1.0);
  f.back = glm::normalize(f.back);
  // Candidates for the right axis, best first: the picture's right, then +Y × back, then +X × back.
  for (const DVec3& r : {glm::cross(forward, DVec3(camera.up)), glm::cross(DVec3(0.0, 1.0, 0.0), f.back),
                         glm::cross(DVec3(1.0, 0.0, 0.0), f.back)}) {
    const DVec3 perpendicular = r - glm::dot(r, f.back) * f.back;
    if (glm::length(perpendicular) > 1e-6 * glm::length(r)) {
      f.right = glm::normalize(perpendicular);
      break;
    }
  }
  f.up = glm::cross(f.back, f.right);
  return f;
}

void add_default_rig(Scene& scene, const Sphere& sphere) {
  // A three-point rig in the camera's frame: a warm key above-left of the camera, a cool dim fill
  // from the right, a rim from behind to separate the silhouette. Powers scale with distance², so
  // the exposure is the same for a model in millimetres or in kilometres.
  const double radius = sphere.radius > 0.0 ? sphere.radius : 1.0;
  const RigFrame frame = rig_frame(scene.camera, sphere.center);
  const DVec3 center = sphere.center, right = frame.right, up = frame.up, back = frame.back;
  const double d = 3.0 * radius;
  auto at = [&](double r, double u, double b) { return center + d * glm::normalize(r * right + u * up + b * back); };
  scene.lights.push_back(Light{rig_light(at(-0.7, 0.8, 0.9), center, 0.75, Vec3(1.0f, 0.96f, 0.9f))});
  scene.lights.push_back(Light{rig_light(at(1.0, 0.1, 0.6), center, 0.22, Vec3(0.85f, 0.9f, 1.0f))});
  scene.lights.push_back(Light{rig_light(at(0.3, 0.9, -1.0), center, 0.45, Vec3(1.0f))});
}

// A light turned with its model by the rotation `turn` (positions and directions alike).
void turn_light(Light& light, const Mat4& turn) {
  std::visit([&turn](auto& s) {
    using T = std::decay_t<decltype(s)>;
    if constexpr (std::is_same_v<T, PointLight>) {
      s.position = transform_point(turn, s.position);
    } else if constexpr (std::is_same_v<T, SpotLight>) {
      s.position = transform_point(turn, s.position);
      s.direction = transform_direction(turn, s.direction);
    } else if constexpr (std::is_same_v<T, DirectionalLight>) {
      s.direction = transform_direction(turn, s.direction);
    } else if constexpr (std::is_same_v<T, GlLight>) {
      s.position = turn * s.position;
      s.spot_direction = transform_direction(turn, s.spot_direction);
    }
  }, light.source);
}

}  // namespace

void light_model_scene(Scene& scene, std::vector<Light> file_lights) {
  const Sphere sphere = world_bounding_sphere(scene);
  if (file_lights.empty()) {
    add_default_rig(scene, sphere);
    return;
  }
  // Model files disagree about light units (KHR_lights_punctual's candela and lux, exporters' watts):
  // keep the file's lights, but bring a model they would leave black or blown out to a visible exposure.
  const double radiance = estimated_radiance(file_lights, sphere);
  if (!(radiance > 1e-12) || !std::isfinite(radiance)) {
    scene.warnings.push_back(scene.name + ": the file's lights do not reach the model; using the default lights instead");
    add_default_rig(scene, sphere);
    return;
  }
  if (radiance < kTargetRadiance / 8.0 || radiance > kTargetRadiance * 8.0) {
    const auto k = static_cast<float>(kTargetRadiance / radiance);
    for (Light& light : file_lights) scale_light(light, k);
    scene.warnings.push_back(fmt::format("{}: the file's {} lights would give radiance {:.3g} on the model; scaled by {:.3g} to expose it",
                                         scene.name, file_lights.size(), radiance, k));
  }
  for (Light& light : file_lights) scene.lights.push_back(std::move(light));
}

Scene scene_from_model(const std::string& path, const ModelFraming& framing) {
  ModelData model = load_model(path);
  if (framing.camera_from_file && model.cameras.empty())
    throw InputError(path, "", "the file has no camera (--camera-from-file needs a glTF camera)");
  Scene scene;
  scene.name = path;
  scene.sources.push_back(path);
  scene.warnings = std::move(model.warnings);
  adopt_model_materials(scene, model, path);
  scene.settings.two_sided = model.two_sided;
  const Mat4 placement = up_axis_turn(model_up_axis(model, framing.up));  // the file's up -> our +Y
  for (Light& light : model.lights) turn_light(light, placement);
  for (std::size_t i = 0; i < model.meshes.size(); ++i) {
    scene.objects.push_back(Object{static_cast<std::uint32_t>(scene.meshes.size()), model.mesh_materials[i], placement});
    scene.meshes.push_back(std::move(model.meshes[i]));
  }
  // By default the model is framed: a file's own cameras often look at a part of it, or at nothing.
  if (framing.camera_from_file) {
    Camera& c = scene.camera = model.cameras.front().camera;
    c.eye = transform_point(placement, c.eye);
    c.target = transform_point(placement, c.target);
    c.up = Vec3(placement * Vec4(c.up, 0.0f));
  } else {
    scene.camera.projection_type = framing.projection;
    frame_camera(scene, framing.direction, framing.aspect);
  }
  light_model_scene(scene, std::move(model.lights));  // the default rig is placed around the camera
  return scene;
}

}  // namespace shadelab
