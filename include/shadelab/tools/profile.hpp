// shadelab/tools/profile.hpp — the radiance along a line of the picture, per channel and per term.
//
// Owns: the pixels a line crosses, reading a render and its per-term images (tools/terms.hpp) along
// them, the first difference, and the profile's CSV and plot. Must not touch: how a render is made (render/), how a plot is drawn (plot.hpp).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "shadelab/image/encode.hpp"
#include "shadelab/scene/scene.hpp"
#include "shadelab/tools/plot.hpp"
#include "shadelab/tools/terms.hpp"

namespace shadelab {

// A segment from (x0, y0) to (x1, y1), pixel indices (column, row), ends included.
struct ProfileLine {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
inline ProfileLine profile_row(int y, int width) { return {0, y, width - 1, y}; }
inline ProfileLine profile_column(int x, int height) { return {x, 0, x, height - 1}; }

// The pixels of a line: n = max(|Δx|, |Δy|) + 1 samples, sample i at round(P0 + (i/(n−1))·(P1 − P0))
// (a DDA: one sample per pixel along the longer axis).
std::vector<std::array<int, 2>> line_pixels(const ProfileLine& line);

// The terms of the local lighting equation, L = emission + ambient + diffuse + specular.
enum class LightingTerm { ambient, diffuse, specular, emission };
inline constexpr std::array<LightingTerm, 4> kLightingTerms{LightingTerm::ambient, LightingTerm::diffuse,
                                                            LightingTerm::specular, LightingTerm::emission};
const char* to_string(LightingTerm term);
// The per-term image (tools/terms.hpp) each one is read from: the four add up to the render (before the
// clamp of gl and none).
TermKind term_kind(LightingTerm term);

struct ProfileOptions {
  ProfileLine line;
  bool terms = false;        // also render the four terms
  EncodeSettings encoding{0.0f, OutputEncoding::linear};  // values as rendered, or exposed / sRGB-encoded
};

struct ProfileSample {
  int x = 0, y = 0;
  Vec3 value{0.0f};                 // the pixel, encoded as ProfileOptions::encoding says
  std::array<Vec3, 4> terms{};      // kLightingTerms' order, when asked for
};

struct Profile {
  std::vector<ProfileSample> samples;
  bool has_terms = false;
  bool linear = true;  // the values are linear radiance (else display-encoded)
};

// Reads `line` (InputError when it leaves the image) of the render of `scene` with `settings`.
Profile measure_profile(const Scene& scene, const RenderSettings& settings, const ProfileOptions& options);
// The same, of pictures already rendered (terms: none, or four images in kLightingTerms' order).
Profile profile_of(const Image& image, const std::vector<Image>& terms, const ProfileOptions& options);

// Δv_i = v_i − v_(i−1) per channel; sample 0 has none (NaN).
std::vector<Vec3> first_difference(const Profile& profile);

// Header and one row per sample: x,y,r,g,b[,ambient_r..emission_b][,dr,dg,db] (the first sample's
// difference left empty).
std::string profile_csv(const Profile& profile, bool difference);
// Panels: the channels; the terms (as luminance Y = 0.2126 R + 0.7152 G + 0.0722 B) when measured; the
// first difference of the channels. The x axis is the sample index along the line; `title` (what was
// profiled: "row 150 of scene.json (...)") follows the quantity in the first panel's title.
Plot profile_plot(const Profile& profile, const std::string& title);

}  // namespace shadelab
