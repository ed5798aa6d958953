// shade_batch(): shade_side() for a vector of points per instruction (see shade_batch.hpp).
// Highway compiles this file once per target (AVX-512, AVX2, SSE4, scalar…): foreach_target.h includes
// it again for each, and HWY_DYNAMIC_DISPATCH picks the best the CPU supports at run time.
#include "shadelab/shading/shade_batch.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "shading/shade_batch.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "hwy/contrib/math/math-inl.h"

#ifndef SHADELAB_SHADE_BATCH_ONCE
#define SHADELAB_SHADE_BATCH_ONCE
namespace shadelab::batch {

// One light with the material side's colours already multiplied in: what every lane reads.
struct LitLight {
  float position[3];
  bool directional;  // w = 0: position holds the unit direction toward the light
  float ambient[3];  // ρa·a_l
  float diffuse[3];  // ρd·d_l
  float specular[3]; // ρs·s_l
  float attenuation[3];
  float spot_direction[3];
  float spot_exponent;
  float spot_cos_cutoff;  // ≤ −1: no cone
};

// Everything uniform over the batch.
struct Uniforms {
  LightingModel model;
  bool true_view;  // V = normalize(eye − p); otherwise V = infinite_view
  bool clamp;      // the gl model's clamp to [0,1]
  bool flip_back_faces;
  float eye[3];
  float infinite_view[3];
  float base[3];  // Le + ρa·A
  float shininess;
  const LitLight* lights;
  std::size_t light_count;
};

// One vector's worth of points: pointers to its first lane; vis_stride between two lights' rows.
struct Lanes {
  const float* p[3];
  const float* n[3];
  const std::uint8_t* front_facing;  // null: all front
  const float* visibility;           // null: all 1
  std::size_t vis_stride;
  float* out[3];
};

}  // namespace shadelab::batch
#endif

HWY_BEFORE_NAMESPACE();
namespace shadelab::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
using batch::Lanes;
using batch::LitLight;
using batch::Uniforms;

template <class D, class V>
HWY_INLINE V Dot(V ax, V ay, V az, V bx, V by, V bz) {
  return hn::Add(hn::Add(hn::Mul(ax, bx), hn::Mul(ay, by)), hn::Mul(az, bz));  // (x + y) + z, as glm
}

// x^n for x ≥ 0: exp(n·log x) where x > 0; at x = 0 exactly what std::pow gives (1 for n = 0, 0 for n > 0,
// +inf for n < 0).
template <class D, class V>
HWY_INLINE V Pow(D d, V x, float n) {
  if (n == 0.0f) return hn::Set(d, 1.0f);
  const V at_zero = hn::Set(d, n > 0.0f ? 0.0f : std::numeric_limits<float>::infinity());
  const auto positive = hn::Gt(x, hn::Zero(d));
  const V safe = hn::IfThenElse(positive, x, hn::Set(d, 1.0f));  // keeps Log away from 0
  return hn::IfThenElse(positive, hn::Exp(d, hn::Mul(hn::Set(d, n), hn::Log(d, safe))), at_zero);
}

// One vector of points: shade_side()'s loop, lane-wise.
template <class D>
HWY_INLINE void ShadeLanes(D d, const Uniforms& u, const Lanes& in) {
  using V = hn::Vec<D>;
  const V zero = hn::Zero(d);
  const V one = hn::Set(d, 1.0f);
  const V px = hn::LoadU(d, in.p[0]), py = hn::LoadU(d, in.p[1]), pz = hn::LoadU(d, in.p[2]);
  V nx = hn::LoadU(d, in.n[0]), ny = hn::LoadU(d, in.n[1]), nz = hn::LoadU(d, in.n[2]);
  if (u.flip_back_faces && in.front_facing) {
    const hn::Rebind<std::uint8_t, D> d8;
    const hn::Rebind<std::int32_t, D> di;
    const auto facing = hn::PromoteTo(di, hn::LoadU(d8, in.front_facing));
    const auto back = hn::RebindMask(d, hn::Eq(facing, hn::Zero(di)));
    nx = hn::IfThenElse(back, hn::Neg(nx), nx);
    ny = hn::IfThenElse(back, hn::Neg(ny), ny);
    nz = hn::IfThenElse(back, hn::Neg(nz), nz);
  }

  // V: toward the eye, or the infinite viewer's constant direction.
  V vx = hn::Set(d, u.infinite_view[0]), vy = hn::Set(d, u.infinite_view[1]), vz = hn::Set(d, u.infinite_view[2]);
  if (u.true_view) {
    const V ex = hn::Sub(hn::Set(d, u.eye[0]), px), ey = hn::Sub(hn::Set(d, u.eye[1]), py),
            ez = hn::Sub(hn::Set(d, u.eye[2]), pz);
    const V len = hn::Sqrt(Dot<D>(ex, ey, ez, ex, ey, ez));
    const auto ok = hn::Gt(len, zero);
    vx = hn::IfThenElse(ok, hn::Div(ex, len), vx);
    vy = hn::IfThenElse(ok, hn::Div(ey, len), vy);
    vz = hn::IfThenElse(ok, hn::Div(ez, len), vz);
  }

  // Le + ρa·A
  V r = hn::Set(d, u.base[0]), g = hn::Set(d, u.base[1]), b = hn::Set(d, u.base[2]);

  for (std::size_t i = 0; i < u.light_count; ++i) {
    const LitLight& light = u.lights[i];
    // The direction toward the light and att·spot (light_incidence()).
    V lx, ly, lz, scale;
    if (light.directional) {
      lx = hn::Set(d, light.position[0]);
      ly = hn::Set(d, light.position[1]);
      lz = hn::Set(d, light.position[2]);
      scale = one;
    } else {
      const V dx = hn::Sub(hn::Set(d, light.position[0]), px), dy = hn::Sub(hn::Set(d, light.position[1]), py),
              dz = hn::Sub(hn::Set(d, light.position[2]), pz);
      const V dist = hn::Sqrt(Dot<D>(dx, dy, dz, dx, dy, dz));
      lx = hn::Div(dx, dist);
      ly = hn::Div(dy, dist);
      lz = hn::Div(dz, dist);
      // 1 / (kc + kl·d + kq·d²), 0 where the denominator is not positive
      const V denom = hn::Add(hn::Add(hn::Set(d, light.attenuation[0]), hn::Mul(hn::Set(d, light.attenuation[1]), dist)),
                              hn::Mul(hn::Mul(hn::Set(d, light.attenuation[2]), dist), dist));
      scale = hn::IfThenElseZero(hn::Gt(denom, zero), hn::Div(one, denom));
      if (light.spot_cos_cutoff > -1.0f) {
        // (−L·ŝ)^exponent inside the cone −L·ŝ ≥ cos(cutoff), 0 outside
        const V cos_alpha = Dot<D>(hn::Neg(lx), hn::Neg(ly), hn::Neg(lz), hn::Set(d, light.spot_direction[0]),
                                   hn::Set(d, light.spot_direction[1]), hn::Set(d, light.spot_direction[2]));
        const V spot = hn::IfThenZeroElse(hn::Lt(cos_alpha, hn::Set(d, light.spot_cos_cutoff)),
                                          Pow(d, hn::Max(cos_alpha, zero), light.spot_exponent));
        scale = hn::Mul(scale, spot);
      }
      scale = hn::IfThenElseZero(hn::Gt(dist, zero), scale);  // a light inside the point lights nothing
    }
    const auto lit = hn::Gt(scale, zero);  // scale = 0: the light is skipped

    const V visible = in.visibility ? hn::LoadU(d, in.visibility + i * in.vis_stride) : one;
    const V n_dot_l = Dot<D>(nx, ny, nz, lx, ly, lz);
    const V cosine = hn::Max(n_dot_l, zero);

    V spec = zero;
    switch (u.model) {
      case LightingModel::lambert:
      case LightingModel::none:
      case LightingModel::toon:    // toon and gooch never get here: shade_batch() lights them point by point
      case LightingModel::gooch:
      case LightingModel::baked: break;
      case LightingModel::phong: {
        // max(R·V, 0)^n with R = 2(N·L)N − L
        const V two_ndl = hn::Mul(hn::Set(d, 2.0f), n_dot_l);
        const V rx = hn::Sub(hn::Mul(two_ndl, nx), lx), ry = hn::Sub(hn::Mul(two_ndl, ny), ly),
                rz = hn::Sub(hn::Mul(two_ndl, nz), lz);
        spec = Pow(d, hn::Max(Dot<D>(rx, ry, rz, vx, vy, vz), zero), u.shininess);
        break;
      }
      case LightingModel::blinn_phong:
      case LightingModel::gl: {
        // max(N·H, 0)^n with H = normalize(L + V) (0 where L + V = 0)
        const V hx = hn::Add(lx, vx), hy = hn::Add(ly, vy), hz = hn::Add(lz, vz);
        const V len = hn::Sqrt(Dot<D>(hx, hy, hz, hx, hy, hz));
        const auto ok = hn::Gt(len, zero);
        const V n_dot_h = Dot<D>(nx, ny, nz, hn::IfThenElseZero(ok, hn::Div(hx, len)),
                                 hn::IfThenElseZero(ok, hn::Div(hy, len)), hn::IfThenElseZero(ok, hn::Div(hz, len)));
        spec = Pow(d, hn::Max(n_dot_h, zero), u.shininess);
        break;
      }
    }
    spec = hn::IfThenElseZero(hn::Gt(n_dot_l, zero), spec);  // f = 0 where N·L ≤ 0

    const auto shadowed = hn::Not(hn::Gt(visible, zero));
    const auto partial = hn::Lt(visible, one);
    const auto channel = [&](V colour, int c) {
      const V a = hn::Set(d, light.ambient[c]);
      const V dif = hn::Mul(cosine, hn::Set(d, light.diffuse[c]));
      const V s = hn::Mul(spec, hn::Set(d, light.specular[c]));
      V term = hn::IfThenElse(partial, hn::Add(a, hn::Mul(visible, hn::Add(dif, s))), hn::Add(hn::Add(a, dif), s));
      term = hn::IfThenElse(shadowed, a, term);
      return hn::IfThenElse(lit, hn::Add(colour, hn::Mul(scale, term)), colour);
    };
    r = channel(r, 0);
    g = channel(g, 1);
    b = channel(b, 2);
  }
  if (u.clamp) {
    r = hn::Min(hn::Max(r, zero), one);
    g = hn::Min(hn::Max(g, zero), one);
    b = hn::Min(hn::Max(b, zero), one);
  }
  hn::StoreU(r, d, in.out[0]);
  hn::StoreU(g, d, in.out[1]);
  hn::StoreU(b, d, in.out[2]);
}

// All N points: whole vectors in place, the last N mod lanes through padded copies.
void ShadeBatch(const Uniforms& u, const Lanes& all, std::size_t count) {
  const hn::ScalableTag<float> d;
  const std::size_t lanes = hn::Lanes(d);
  std::size_t k = 0;
  for (; k + lanes <= count; k += lanes) {
    Lanes in = all;
    for (int c = 0; c < 3; ++c) {
      in.p[c] += k;
      in.n[c] += k;
      in.out[c] += k;
    }
    if (in.front_facing) in.front_facing += k;
    if (in.visibility) in.visibility += k;
    ShadeLanes(d, u, in);
  }
  const std::size_t rest = count - k;
  if (rest == 0) return;
  // The tail: copies padded with a harmless point (origin, normal +Z, front-facing, visible).
  std::vector<float> scratch(9 * lanes + (all.visibility ? u.light_count * lanes : 0), 0.0f);
  std::vector<std::uint8_t> facing(lanes, 1);
  Lanes in{};
  for (int c = 0; c < 3; ++c) {
    float* p = scratch.data() + c * lanes;
    float* n = scratch.data() + (3 + c) * lanes;
    std::copy_n(all.p[c] + k, rest, p);
    std::copy_n(all.n[c] + k, rest, n);
    if (c == 2) std::fill(n + rest, n + lanes, 1.0f);
    in.p[c] = p;
    in.n[c] = n;
    in.out[c] = scratch.data() + (6 + c) * lanes;
  }
  if (all.front_facing) {
    std::copy_n(all.front_facing + k, rest, facing.data());
    in.front_facing = facing.data();
  }
  if (all.visibility) {
    float* v = scratch.data() + 9 * lanes;
    for (std::size_t i = 0; i < u.light_count; ++i) {
      std::fill(v + i * lanes, v + (i + 1) * lanes, 1.0f);
      std::copy_n(all.visibility + i * all.vis_stride + k, rest, v + i * lanes);
    }
    in.visibility = v;
    in.vis_stride = lanes;
  }
  ShadeLanes(d, u, in);
  for (int c = 0; c < 3; ++c) std::copy_n(in.out[c], rest, all.out[c] + k);
}

const char* TargetName() { return hwy::TargetName(HWY_TARGET); }

}  // namespace shadelab::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace shadelab {
HWY_EXPORT(ShadeBatch);
HWY_EXPORT(TargetName);

const char* shade_batch_target() { return HWY_DYNAMIC_DISPATCH(TargetName)(); }

void shade_batch(const ShadingContext& context, const PointBatch& points, const SurfaceColours& m,
                 const ColourBatch& out, std::span<const float> visibility) {
  const std::size_t count = points.px.size();
  const auto same = [count](std::size_t size) { return size == count; };
  if (!same(points.py.size()) || !same(points.pz.size()) || !same(points.nx.size()) || !same(points.ny.size()) ||
      !same(points.nz.size()) || (!points.front_facing.empty() && !same(points.front_facing.size())) ||
      out.r.size() < count || out.g.size() < count || out.b.size() < count ||
      (!visibility.empty() && visibility.size() != context.lights.size() * count))
    throw std::invalid_argument("shade_batch: the point, colour and visibility arrays' lengths disagree");
  if (count == 0) return;

  // GL_LIGHTING disabled: the current colour, unlit, clamped to [0,1].
  if (context.model == LightingModel::none || context.model == LightingModel::baked) {
    const Vec3 c = context.model == LightingModel::none ? glm::clamp(m.diffuse, Vec3(0.0f), Vec3(1.0f)) : m.diffuse;
    std::fill_n(out.r.begin(), count, c.r);
    std::fill_n(out.g.begin(), count, c.g);
    std::fill_n(out.b.begin(), count, c.b);
    return;
  }

  // The non-photorealistic models through the scalar shade_side(), point by point: their steps and
  // thresholds (a band edge, the highlight's disc) must fall exactly where shade()'s do, which a vector
  // power that differs from std::pow in the last bits would not promise.
  if (context.model == LightingModel::toon || context.model == LightingModel::gooch) {
    const std::size_t light_count = context.lights.size();
    std::vector<float> seen(visibility.empty() ? 0 : light_count);
    for (std::size_t k = 0; k < count; ++k) {
      const bool flip = context.two_sided && !points.front_facing.empty() && points.front_facing[k] == 0;
      const Vec3 n(points.nx[k], points.ny[k], points.nz[k]);
      for (std::size_t i = 0; i < seen.size(); ++i) seen[i] = visibility[i * count + k];
      const Vec3 c = shade_side(context, Vec3(points.px[k], points.py[k], points.pz[k]), flip ? -n : n, m, seen);
      out.r[k] = c.r, out.g[k] = c.g, out.b[k] = c.b;
    }
    return;
  }

  std::vector<batch::LitLight> lights(context.lights.size());
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const ShadingLight& l = context.lights[i];
    batch::LitLight& b = lights[i];
    b.directional = l.position.w == 0.0f;
    const Vec3 a = m.ambient * l.ambient, dif = m.diffuse * l.diffuse, s = m.specular * l.specular;
    for (int c = 0; c < 3; ++c) {
      b.position[c] = l.position[c];
      b.ambient[c] = a[c];
      b.diffuse[c] = dif[c];
      b.specular[c] = s[c];
      b.attenuation[c] = l.attenuation[c];
      b.spot_direction[c] = l.spot_direction[c];
    }
    b.spot_exponent = l.spot_exponent;
    b.spot_cos_cutoff = l.spot_cos_cutoff;
  }
  const bool gl = context.model == LightingModel::gl;
  batch::Uniforms u{};
  u.model = context.model;
  u.true_view = (!gl || context.local_viewer) && !context.orthographic;
  u.clamp = gl;
  u.flip_back_faces = context.two_sided;
  const Vec3 base = m.emission + m.ambient * context.global_ambient;
  for (int c = 0; c < 3; ++c) {
    u.eye[c] = context.eye[c];
    u.infinite_view[c] = context.infinite_view[c];
    u.base[c] = base[c];
  }
  u.shininess = m.shininess;
  u.lights = lights.data();
  u.light_count = lights.size();

  batch::Lanes all{};
  all.p[0] = points.px.data(), all.p[1] = points.py.data(), all.p[2] = points.pz.data();
  all.n[0] = points.nx.data(), all.n[1] = points.ny.data(), all.n[2] = points.nz.data();
  all.front_facing = points.front_facing.empty() ? nullptr : points.front_facing.data();
  all.visibility = visibility.empty() ? nullptr : visibility.data();
  all.vis_stride = count;
  all.out[0] = out.r.data(), all.out[1] = out.g.data(), all.out[2] = out.b.data();
  HWY_DYNAMIC_DISPATCH(ShadeBatch)(u, all, count);
}

}  // namespace shadelab
#endif
