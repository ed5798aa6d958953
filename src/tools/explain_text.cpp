// src/tools/explain_text.cpp — an explained pixel as a student reads it (tools/explain.hpp).
//
// Owns: the words and the layout of `shadelab explain`'s text: every number beside the formula it comes
// from, in the notation of lighting.hpp. Must not compute any lighting: it prints a PixelExplanation.
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "shadelab/tools/explain.hpp"

namespace shadelab {
namespace {

std::string v3(Vec3 v) { return fmt::format("({:.6g}, {:.6g}, {:.6g})", v.x, v.y, v.z); }
std::string num(float f) { return std::isinf(f) ? std::string("infinity") : fmt::format("{:.6g}", f); }

// The scene light behind prepared light i (prepare_lights keeps the enabled ones, in order).
const Light* enabled_light(const Scene& scene, std::size_t i) {
  for (const Light& l : scene.lights)
    if (l.enabled && i-- == 0) return &l;
  return nullptr;
}

// The light as the scene gives it, and where its colours a_l, d_l, s_l come from (lighting.hpp).
std::string light_name(const Scene& scene, std::size_t i) {
  const Light* light = enabled_light(scene, i);
  if (!light) return "light";
  struct Namer {
    std::string operator()(const PointLight& p) const {
      return fmt::format("point light at {}, power {} W, colour {}; d_l = s_l = power*colour/(4*pi^2), a_l = 0",
                         v3(p.position), num(p.power), v3(p.color));
    }
    std::string operator()(const DirectionalLight& d) const {
      return fmt::format("directional light along {}, irradiance {}, colour {}; d_l = s_l = irradiance*colour/pi, a_l = 0",
                         v3(d.direction), num(d.intensity), v3(d.color));
    }
    std::string operator()(const SpotLight& s) const {
      return fmt::format("spot light at {} toward {}, power {} W, cutoff {} deg, exponent {}; d_l = s_l = "
                         "power*colour/(4*pi^2), a_l = 0",
                         v3(s.position), v3(s.direction), num(s.power), num(s.cutoff), num(s.exponent));
    }
    std::string operator()(const GlLight& g) const {
      return fmt::format("OpenGL light at ({:.6g}, {:.6g}, {:.6g}, {:.6g}) (w = 0: a direction); a_l, d_l, s_l as given",
                         g.position.x, g.position.y, g.position.z, g.position.w);
    }
  };
  return std::visit(Namer{}, light->source);
}

std::string_view specular_name(LightingModel m) {
  switch (m) {
    case LightingModel::phong: return "R.V";
    case LightingModel::blinn_phong:
    case LightingModel::gl: return "N.H";
    default: return "";
  }
}

// One lit point: the material, Le, ρa·A, each light, the sum and the clamp.
void write_breakdown(std::string& out, const ShadingBreakdown& b, const Scene& scene, bool shadows, const std::string& indent) {
  const auto line = [&](const std::string& text) { out += indent + text + "\n"; };
  const SurfaceColours& m = b.colours;
  if (b.model == LightingModel::none) {
    line("lighting none (GL_LIGHTING off): L = clamp(rho_d, 0, 1)");
    line(fmt::format("rho_d = {}  ->  L = {}", v3(m.diffuse), v3(b.colour)));
    return;
  }
  line(fmt::format("P = {}   N = {}   V = {}  ({})", v3(b.position), v3(b.normal), v3(b.view),
                   b.infinite_viewer ? "the eye-space +Z axis: OpenGL without GL_LIGHT_MODEL_LOCAL_VIEWER, or an orthographic camera"
                                     : "normalize(eye - P)"));
  line(fmt::format("material: rho_a = {}, rho_d = {}, rho_s = {}, shininess n = {}, emission Le = {}", v3(m.ambient),
                   v3(m.diffuse), v3(m.specular), num(m.shininess), v3(m.emission)));
  line("L = Le + rho_a*A + sum over lights of att*spot*(rho_a*a_l + v*(rho_d*max(N.L,0)*d_l + rho_s*S*s_l))");
  line(fmt::format("  emission        Le      = {}", v3(b.emission)));
  line(fmt::format("  global ambient  rho_a*A = {}", v3(b.global_ambient)));
  const std::vector<ShadingLight> lights = prepare_lights(scene.lights);
  for (std::size_t i = 0; i < b.lights.size(); ++i) {
    const LightBreakdown& l = b.lights[i];
    line(fmt::format("  light {}: {}", i, light_name(scene, i)));
    if (i < lights.size())
      line(fmt::format("    a_l = {}, d_l = {}, s_l = {}", v3(lights[i].ambient), v3(lights[i].diffuse), v3(lights[i].specular)));
    line(fmt::format("    L = {} (toward the light), distance d = {}", v3(l.incidence.to_light), num(l.incidence.distance)));
    if (std::isinf(l.incidence.distance)) {
      line("    a directional light: no attenuation and no cone, att*spot = 1");
    } else {
      const Vec3 k = i < lights.size() ? lights[i].attenuation : Vec3(1.0f, 0.0f, 0.0f);
      const float d = l.incidence.distance;
      line(fmt::format("    attenuation att = 1/(kc + kl*d + kq*d^2) = 1/({} + {}*{} + {}*{}^2) = {}", num(k.x), num(k.y), num(d),
                       num(k.z), num(d), num(l.attenuation)));
      line(fmt::format("    spot factor = {}   ({}), att*spot = {}", num(l.spot),
                       i < lights.size() && lights[i].spot_cos_cutoff > -1.0f
                           ? "(-L.spot_direction)^exponent inside the cone, 0 outside"
                           : "no cone",
                       num(l.incidence.scale)));
    }
    if (l.skipped) {
      line("    att*spot = 0: this light adds nothing here");
      continue;
    }
    line(shadows ? fmt::format("    shadow visibility v = {}   (1: the light reaches the point, 0: it is blocked)", num(l.visibility))
                 : "    shadow visibility v = 1   (shadows are off: every light reaches every point)");
    const LightTerms& t = l.terms;
    line(fmt::format("    N.L = {}", num(t.n_dot_l)));
    if (!(l.visibility > 0.0f)) {
      line("    in shadow: only its ambient term counts (the diffuse and specular terms need the light to arrive)");
      line(fmt::format("    ambient   att*spot*rho_a*a_l              = {}", v3(l.incidence.scale * t.ambient)));
      line(fmt::format("    this light adds                           = {}", v3(l.contribution)));
      continue;
    }
    if (!specular_name(b.model).empty()) {
      if (t.n_dot_l > 0.0f)
        line(fmt::format("    {} = {}, S = max({}, 0)^n = {}", specular_name(b.model), num(t.specular_cosine),
                         specular_name(b.model), num(t.specular_factor)));
      else
        line("    N.L <= 0: no specular (f = 0)");
    }
    const float s = l.incidence.scale, v = l.visibility;
    line(fmt::format("    ambient   att*spot*rho_a*a_l              = {}", v3(s * t.ambient)));
    line(fmt::format("    diffuse   att*spot*v*rho_d*max(N.L,0)*d_l = {}", v3(s * v * t.diffuse)));
    line(fmt::format("    specular  att*spot*v*rho_s*S*s_l          = {}", v3(s * v * t.specular)));
    line(fmt::format("    this light adds                           = {}", v3(l.contribution)));
  }
  line(fmt::format("  sum  L = {}", v3(b.sum)));
  if (b.clamped)
    line(fmt::format("  OpenGL clamps the lit colour to [0,1]: {}", v3(b.colour)));
  else
    line("  no clamp here (lambert, phong and blinn-phong keep radiance above 1; the image module clamps at the end)");
}

}  // namespace

std::string explanation_text(const PixelExplanation& e, const Scene& scene) {
  std::string out = fmt::format("pixel ({}, {}) of {}x{}: {} back end, {} lighting, {} shading\n", e.pixel.x, e.pixel.y,
                                e.width, e.height, to_string(e.backend), to_string(e.lighting), to_string(e.shading));
  if (!e.hit) {
    out += fmt::format("background: the camera ray meets no triangle here, so the pixel is the background {}\n",
                       v3(e.radiance));
  } else {
    const Mesh& mesh = scene.meshes[e.mesh];
    out += fmt::format("hit: object {}, mesh {} ({} triangles), triangle {}, material \"{}\", {} face{}\n", e.object, e.mesh,
                       mesh.triangle_count(), e.triangle, e.material, e.front_facing ? "front" : "back",
                       e.back_material ? " (two-sided: lit with the back material and the flipped normal)" : "");
    out += fmt::format("  point seen            P  = {}\n", v3(e.position));
    out += fmt::format("  geometric normal      Ng = {}   (unit (p1 - p0) x (p2 - p0))\n", v3(e.geometric_normal));
    if (e.interpolated_normal)
      out += fmt::format("  interpolated normal   n  = {}, |n| = {}; shading normal N = n/|n|\n", v3(*e.interpolated_normal),
                         num(glm::length(*e.interpolated_normal)));
    if (e.mapped_normal && e.at_point) {
      const Vec3 plain = e.interpolated_normal ? glm::normalize(*e.interpolated_normal) : *e.mapped_normal;
      const bool same = *e.mapped_normal == plain || *e.mapped_normal == -plain;
      out += same ? "  the maps leave the normal alone (no normal or bump map)\n"
                  : fmt::format("  normal / bump mapping moved the shading normal to N' = {}, {} degrees from n/|n|\n",
                                v3(*e.mapped_normal),
                                num(glm::degrees(std::acos(glm::clamp(std::abs(glm::dot(*e.mapped_normal, plain)), 0.0f, 1.0f)))));
      out += "  the diffuse map and the vertex colour multiply rho_a and rho_d (the material line below shows them applied)\n";
    } else if (!e.textured && e.lit_where == LitWhere::pixel) {
      out += "  no bump or normal map: the shading normal is the interpolated vertex normal\n";
    }
    for (const std::string& note : e.notes) out += "  note: " + note + "\n";
    switch (e.lit_where) {
      case LitWhere::pixel: out += "lit at the pixel (Phong shading: the lighting sum evaluated here)\n"; break;
      case LitWhere::centroid:
        out += "lit once per triangle (flat shading): at the centroid (p0 + p1 + p2)/3 with the unit face normal; every "
               "pixel of the triangle takes this colour\n";
        break;
      case LitWhere::vertices:
        out += "lit at the three vertices (Gouraud shading), the colours interpolated with the pixel's perspective-correct "
               "barycentric weights\n";
        break;
      case LitWhere::provoking_vertex:
        out += "lit once per triangle at its provoking vertex (flat shading with the OpenGL models: the LAST vertex of "
               "the triangle, with its own normal, as glShadeModel(GL_FLAT))\n";
        break;
    }
    const bool shadows = !e.visibility.empty();
    if (e.at_point) write_breakdown(out, *e.at_point, scene, shadows, "  ");
    for (const VertexExplanation& v : e.vertices) {
      out += fmt::format("  vertex {} of the mesh, weight {}:\n", v.index, num(v.weight));
      write_breakdown(out, v.lighting, scene, shadows, "    ");
      if (v.colour != v.lighting.colour)
        out += fmt::format("    the rasterizer lights vertices in SIMD (shade_batch): the same inputs give c{} = {}\n", v.index,
                           v3(v.colour));
      if (v.rendered) out += fmt::format("    (the vertex stage's own value: {})\n", v3(*v.rendered));
    }
    if (e.lit_where == LitWhere::vertices) {
      std::string terms;
      for (const VertexExplanation& v : e.vertices) terms += fmt::format("{}{}*c{}", terms.empty() ? "" : " + ", num(v.weight), v.index);
      out += fmt::format("  interpolated: {} = {}\n", terms, v3(e.explained));
    }
  }
  out += fmt::format("value: the render wrote L = {} (linear radiance)\n", v3(e.radiance));
  if (e.hit && (e.at_point || !e.vertices.empty())) {
    out += fmt::format("  the explanation adds up to {}", v3(e.explained));
    if (e.at_point && e.at_point->colour != e.explained)
      out += " (the rasterizer shades pixels in SIMD, shade_batch: the scalar terms above differ by float rounding)";
    out += "\n";
  }
  out += fmt::format("  exposure {} EV: L*2^EV = {}  (the value a .pfm or .exr holds)\n", num(e.exposure), v3(e.linear));
  if (e.srgb)
    out += fmt::format("  sRGB curve (12.92c below 0.0031308, else 1.055c^(1/2.4) - 0.055): {}\n", v3(e.encoded));
  else
    out += fmt::format("  linear encoding (no curve): {}\n", v3(e.encoded));
  out += fmt::format("  8 bits: round(255*clamp(c, 0, 1)) = ({}, {}, {})  (the .png value)\n", e.srgb8[0], e.srgb8[1],
                     e.srgb8[2]);
  return out;
}

}  // namespace shadelab
