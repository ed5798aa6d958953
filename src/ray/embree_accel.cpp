// src/ray/embree_accel.cpp — Embree 3 behind the TriangleAccelerator interface.
//
// Owns: the Embree device (its TBB threads capped to the project's thread count), the scene build,
// and the conversion of rays and hits. Must not touch: shading, scenes. Without SHADELAB_HAVE_EMBREE
// only the stubs at the end are compiled.
#include "shadelab/ray/embree_accel.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#ifdef SHADELAB_HAVE_EMBREE
#include <embree3/rtcore.h>

#include <cstring>

#include "shadelab/core/parallel.hpp"
#endif

namespace shadelab {

EmbreeAccelerator::EmbreeAccelerator(EmbreeAccelerator&& other) noexcept
    : device_(std::exchange(other.device_, nullptr)), scene_(std::exchange(other.scene_, nullptr)) {}

EmbreeAccelerator& EmbreeAccelerator::operator=(EmbreeAccelerator&& other) noexcept {
  if (this != &other) {
    release();
    device_ = std::exchange(other.device_, nullptr);
    scene_ = std::exchange(other.scene_, nullptr);
  }
  return *this;
}

EmbreeAccelerator::~EmbreeAccelerator() { release(); }

#ifdef SHADELAB_HAVE_EMBREE

bool embree_available() { return true; }

namespace {

// Back-face culling as an intersection filter: Embree's geometric normal Ng points the way of the
// project's CCW normal (p1 − p0) × (p2 − p0) (the one-triangle test pins this down), so a triangle
// faces away from the ray (is_back_facing) when dot(Ng, d) > 0; such a candidate is rejected and the
// traversal goes on to the next.
void reject_back_faces(const RTCFilterFunctionNArguments* args) {
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    const float facing = RTCHitN_Ng_x(args->hit, args->N, i) * RTCRayN_dir_x(args->ray, args->N, i) +
                         RTCHitN_Ng_y(args->hit, args->N, i) * RTCRayN_dir_y(args->ray, args->N, i) +
                         RTCHitN_Ng_z(args->hit, args->N, i) * RTCRayN_dir_z(args->ray, args->N, i);
    if (facing > 0.0f) args->valid[i] = 0;
  }
}

RTCRay to_embree(const Ray& ray) {
  RTCRay r{};
  r.org_x = ray.origin.x;
  r.org_y = ray.origin.y;
  r.org_z = ray.origin.z;
  r.tnear = ray.t_min;
  r.dir_x = ray.direction.x;
  r.dir_y = ray.direction.y;
  r.dir_z = ray.direction.z;
  r.time = 0.0f;
  r.tfar = ray.t_max;
  r.mask = ~0u;
  r.id = 0;
  r.flags = 0;
  return r;
}

void throw_on_error(RTCDevice device, const char* what) {
  const RTCError e = rtcGetDeviceError(device);
  if (e != RTC_ERROR_NONE) throw std::runtime_error(std::string("Embree: ") + what + " failed (error " + std::to_string(e) + ")");
}

}  // namespace

EmbreeAccelerator::EmbreeAccelerator(std::span<const WorldTriangle> triangles, int threads) {
  const std::string config = "threads=" + std::to_string(resolve_threads(threads));
  device_ = rtcNewDevice(config.c_str());
  if (device_ == nullptr) throw std::runtime_error("Embree: could not create a device");
  scene_ = rtcNewScene(device_);
  // Robust: no shortcuts that could let a ray slip between two triangles sharing an edge.
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_MEDIUM);
  if (!triangles.empty()) {
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    // Three vertices per triangle (WorldTriangle's own layout: nine packed floats), indices 3i, 3i+1, 3i+2.
    static_assert(sizeof(WorldTriangle) == 9 * sizeof(float));
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                 3 * sizeof(float), 3 * triangles.size()));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(unsigned), triangles.size()));
    throw_on_error(device_, "allocating the triangle buffers");
    std::memcpy(vertices, triangles.data(), triangles.size_bytes());
    for (std::size_t i = 0; i < 3 * triangles.size(); ++i) indices[i] = static_cast<unsigned>(i);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene_, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(scene_);
  throw_on_error(device_, "building the scene");
}

void EmbreeAccelerator::release() {
  if (scene_ != nullptr) rtcReleaseScene(scene_);
  if (device_ != nullptr) rtcReleaseDevice(device_);
  scene_ = nullptr;
  device_ = nullptr;
}

// Embree reports the hit point as (1 − u − v)·p0 + u·p1 + v·p2: (b0, b1, b2) = (1 − u − v, u, v).
TriangleHit EmbreeAccelerator::intersect(const Ray& ray, TraceOptions options) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  if (options.cull_back_faces) context.filter = reject_back_faces;
  alignas(16) RTCRayHit query;
  query.ray = to_embree(ray);
  query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context, &query);
  TriangleHit hit;
  if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  hit.triangle = query.hit.primID;
  hit.t = query.ray.tfar;
  hit.barycentric = Vec3(1.0f - query.hit.u - query.hit.v, query.hit.u, query.hit.v);
  return hit;
}

// rtcOccluded1 stops at the first hit it finds and marks it by setting tfar to −∞.
bool EmbreeAccelerator::occluded(const Ray& ray) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  alignas(16) RTCRay query = to_embree(ray);
  rtcOccluded1(scene_, &context, &query);
  return query.tfar < 0.0f;
}

#else  // no Embree in this build

bool embree_available() { return false; }

EmbreeAccelerator::EmbreeAccelerator(std::span<const WorldTriangle>, int) {
  throw std::runtime_error("this shadelab was built without Embree (install libembree-dev and reconfigure)");
}
void EmbreeAccelerator::release() {}
TriangleHit EmbreeAccelerator::intersect(const Ray&, TraceOptions) const { return {}; }
bool EmbreeAccelerator::occluded(const Ray&) const { return false; }

#endif

}  // namespace shadelab
