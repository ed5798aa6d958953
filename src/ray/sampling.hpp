// src/ray/sampling.hpp — random numbers and the sampling routines of the path tracer (private).
//
// Owns: the counter-seeded PCG32 stream, orthonormal frames, and the warps from [0,1)² to directions
// with their densities. Must not touch: anything with state beyond one stream — every sample of every
// pixel has its own, which is what makes the image independent of the thread count.
#pragma once

#include <cmath>
#include <cstdint>

#include "shadelab/core/math.hpp"

namespace shadelab {

// SplitMix64 (Steele, Lea, Flood 2014): a strong 64-bit mix, used to turn counters into seeds.
inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// PCG32 (O'Neill 2014, XSH-RR output), its state and stream chosen by hashing (seed, pixel, sample):
// a counter-based seeding, so no two samples share numbers and none depends on who ran before.
class Rng {
 public:
  Rng(std::uint64_t seed, std::uint64_t pixel, std::uint64_t sample) {
    const std::uint64_t key = splitmix64(splitmix64(seed) ^ (pixel * 0x9e3779b97f4a7c15ull)) ^ sample;
    increment_ = (splitmix64(key ^ 0xda3e39cb94b95bdbull) << 1u) | 1u;
    state_ = 0;
    next_u32();
    state_ += splitmix64(key);
    next_u32();
  }
  std::uint32_t next_u32() {
    const std::uint64_t old = state_;
    state_ = old * 6364136223846793005ull + increment_;
    const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
    const auto rot = static_cast<std::uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }
  // Uniform in [0, 1): the top 24 bits, so 1 is never returned.
  float next_float() { return static_cast<float>(next_u32() >> 8) * 0x1p-24f; }

 private:
  std::uint64_t state_ = 0;
  std::uint64_t increment_ = 1;
};

// A right-handed orthonormal frame (t, b, n) around unit n (Duff et al., JCGT 2017).
struct Frame {
  Vec3 t, b, n;
  explicit Frame(Vec3 normal) : n(normal) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float c = n.x * n.y * a;
    t = Vec3(1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x);
    b = Vec3(c, sign + n.y * n.y * a, -n.y);
  }
  Vec3 to_world(Vec3 local) const { return local.x * t + local.y * b + local.z * n; }
};

// Cosine-weighted hemisphere around +z (Malley's method): p(ω) = cosθ/π.
inline Vec3 sample_cosine_hemisphere(float u1, float u2) {
  const float r = std::sqrt(u1);
  const float phi = 2.0f * kPi * u2;
  return Vec3(r * std::cos(phi), r * std::sin(phi), std::sqrt(glm::max(0.0f, 1.0f - u1)));
}

// The Phong lobe around +z: cos α = u1^(1/(n+1)), p(ω) = (n+1)/(2π)·cos^n α.
inline Vec3 sample_phong_lobe(float shininess, float u1, float u2) {
  const float cos_alpha = std::pow(u1, 1.0f / (shininess + 1.0f));
  const float sin_alpha = std::sqrt(glm::max(0.0f, 1.0f - cos_alpha * cos_alpha));
  const float phi = 2.0f * kPi * u2;
  return Vec3(sin_alpha * std::cos(phi), sin_alpha * std::sin(phi), cos_alpha);
}

// A uniform point on a triangle (Turk 1990): barycentrics (1 − √u1, √u1(1 − u2), √u1·u2).
inline Vec3 sample_triangle(float u1, float u2) {
  const float s = std::sqrt(u1);
  return Vec3(1.0f - s, s * (1.0f - u2), s * u2);
}

// Veach's power heuristic (β = 2) for two strategies with one sample each.
inline float power_heuristic(float pdf_a, float pdf_b) {
  const float a = pdf_a * pdf_a, b = pdf_b * pdf_b;
  return a + b > 0.0f ? a / (a + b) : 0.0f;
}

}  // namespace shadelab
