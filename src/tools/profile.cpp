// tools/profile.cpp — owns profiles: pixels along a line, per-term renders, CSV and plot panels.
#include "shadelab/tools/profile.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>

#include <fmt/format.h>

#include "shadelab/core/error.hpp"
#include "shadelab/render/render.hpp"

namespace shadelab {

std::vector<std::array<int, 2>> line_pixels(const ProfileLine& l) {
  const int n = std::max(std::abs(l.x1 - l.x0), std::abs(l.y1 - l.y0)) + 1;
  std::vector<std::array<int, 2>> pixels;
  pixels.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = n == 1 ? 0.0 : static_cast<double>(i) / (n - 1);
    pixels.push_back({static_cast<int>(std::lround(l.x0 + t * (l.x1 - l.x0))),
                      static_cast<int>(std::lround(l.y0 + t * (l.y1 - l.y0)))});
  }
  return pixels;
}

TermKind term_kind(LightingTerm term) {
  switch (term) {
    case LightingTerm::ambient: return TermKind::ambient;
    case LightingTerm::diffuse: return TermKind::diffuse;
    case LightingTerm::specular: return TermKind::specular;
    case LightingTerm::emission: return TermKind::emission;
  }
  return TermKind::diffuse;
}

const char* to_string(LightingTerm term) {
  switch (term) {
    case LightingTerm::ambient: return "ambient";
    case LightingTerm::diffuse: return "diffuse";
    case LightingTerm::specular: return "specular";
    case LightingTerm::emission: return "emission";
  }
  return "?";
}

namespace {

Vec3 encoded(Vec3 v, const EncodeSettings& e) {
  Image one(1, 1, v);
  return apply_encoding(one, e).pixels[0];
}

void check_inside(const ProfileLine& l, int width, int height) {
  for (auto [x, y] : {std::array<int, 2>{l.x0, l.y0}, std::array<int, 2>{l.x1, l.y1}})
    if (x < 0 || x >= width || y < 0 || y >= height)
      throw InputError({}, "--row/--column/--line",
                       fmt::format("pixel ({}, {}) is outside the {}x{} picture (columns 0..{}, rows 0..{})", x, y,
                                   width, height, width - 1, height - 1));
}

}  // namespace

Profile profile_of(const Image& image, const std::vector<Image>& terms, const ProfileOptions& options) {
  check_inside(options.line, image.width, image.height);
  Profile profile;
  profile.has_terms = terms.size() == kLightingTerms.size();
  profile.linear = options.encoding.encoding.value_or(OutputEncoding::srgb) == OutputEncoding::linear;
  for (auto [x, y] : line_pixels(options.line)) {
    ProfileSample s;
    s.x = x;
    s.y = y;
    s.value = encoded(image.at(x, y), options.encoding);
    if (profile.has_terms)
      for (std::size_t t = 0; t < terms.size(); ++t) s.terms[t] = encoded(terms[t].at(x, y), options.encoding);
    profile.samples.push_back(s);
  }
  return profile;
}

Profile measure_profile(const Scene& scene, const RenderSettings& settings, const ProfileOptions& options) {
  check_inside(options.line, settings.width, settings.height);
  const Image image = render(scene, settings);
  std::vector<Image> terms;
  if (options.terms && settings.backend == Backend::path)
    throw InputError({}, "--terms", "needs --backend raster or ray: the path tracer's picture is not a sum of local terms");
  if (options.terms) {  // the per-term images of tools/terms.hpp, in kLightingTerms' order
    std::vector<TermRequest> which;
    for (LightingTerm term : kLightingTerms) which.push_back(TermRequest{term_kind(term)});
    for (TermImage& t : render_terms(scene, settings, which)) terms.push_back(std::move(t.image));
  }
  return profile_of(image, terms, options);
}

std::vector<Vec3> first_difference(const Profile& profile) {
  std::vector<Vec3> d(profile.samples.size(), Vec3(std::numeric_limits<float>::quiet_NaN()));
  for (std::size_t i = 1; i < profile.samples.size(); ++i) d[i] = profile.samples[i].value - profile.samples[i - 1].value;
  return d;
}

std::string profile_csv(const Profile& profile, bool difference) {
  std::string out = "x,y,r,g,b";
  if (profile.has_terms)
    for (LightingTerm t : kLightingTerms) out += fmt::format(",{0}_r,{0}_g,{0}_b", to_string(t));
  if (difference) out += ",dr,dg,db";
  out += "\n";
  const std::vector<Vec3> d = first_difference(profile);
  for (std::size_t i = 0; i < profile.samples.size(); ++i) {
    const ProfileSample& s = profile.samples[i];
    out += fmt::format("{},{},{:.9g},{:.9g},{:.9g}", s.x, s.y, s.value.x, s.value.y, s.value.z);
    if (profile.has_terms)
      for (const Vec3& t : s.terms) out += fmt::format(",{:.9g},{:.9g},{:.9g}", t.x, t.y, t.z);
    if (difference) out += i == 0 ? std::string(",,,") : fmt::format(",{:.9g},{:.9g},{:.9g}", d[i].x, d[i].y, d[i].z);
    out += "\n";
  }
  return out;
}

namespace {

double luminance(Vec3 c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

// The three channels, red under green under blue and each narrower, so that equal channels (a grey
// surface) still show all three.
std::vector<PlotSeries> channel_series(const std::vector<Vec3>& values) {
  std::vector<PlotSeries> series{{"R", {0.85f, 0.1f, 0.1f}, {}, 4.0f},
                                 {"G", {0.1f, 0.6f, 0.15f}, {}, 2.5f},
                                 {"B", {0.15f, 0.3f, 0.95f}, {}, 1.2f}};
  for (const Vec3& v : values)
    for (int c = 0; c < 3; ++c) series[static_cast<std::size_t>(c)].y.push_back(v[c]);
  return series;
}

}  // namespace

Plot profile_plot(const Profile& profile, const std::string& title) {
  Plot plot;
  std::vector<Vec3> values;
  for (std::size_t i = 0; i < profile.samples.size(); ++i) {
    plot.x.push_back(static_cast<double>(i));
    values.push_back(profile.samples[i].value);
  }
  const std::string quantity = profile.linear ? "radiance (linear)" : "encoded value";
  plot.panels.push_back({title.empty() ? quantity : quantity + ", " + title, channel_series(values)});
  if (profile.has_terms) {
    PlotPanel terms{"terms, luminance Y", {}};
    const Vec3 colours[] = {{0.45f, 0.45f, 0.45f}, {0.1f, 0.45f, 0.8f}, {0.9f, 0.55f, 0.05f}, {0.75f, 0.15f, 0.6f}};
    for (std::size_t t = 0; t < kLightingTerms.size(); ++t) {
      PlotSeries s{to_string(kLightingTerms[t]), colours[t], {}, 2.0f};
      for (const ProfileSample& p : profile.samples) s.y.push_back(luminance(p.terms[t]));
      terms.series.push_back(std::move(s));
    }
    plot.panels.push_back(std::move(terms));
  }
  plot.panels.push_back({"first difference  \u0394v = v[i] \u2212 v[i\u22121]", channel_series(first_difference(profile))});
  plot.x_label = "sample along the line (pixels)";
  return plot;
}

}  // namespace shadelab
