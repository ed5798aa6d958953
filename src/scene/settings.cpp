#include "shadelab/scene/settings.hpp"

#include <array>
#include <utility>

namespace shadelab {
namespace {

template <class Enum, std::size_t N>
using Names = std::array<std::pair<Enum, std::string_view>, N>;

constexpr Names<LightingModel, 8> kLighting{{{LightingModel::lambert, "lambert"},
                                             {LightingModel::phong, "phong"},
                                             {LightingModel::blinn_phong, "blinn-phong"},
                                             {LightingModel::gl, "gl"},
                                             {LightingModel::none, "none"},
                                             {LightingModel::toon, "toon"},
                                             {LightingModel::gooch, "gooch"},
                                             {LightingModel::baked, "baked"}}};
constexpr Names<ShadingModel, 3> kShading{
    {{ShadingModel::flat, "flat"}, {ShadingModel::gouraud, "gouraud"}, {ShadingModel::phong, "phong"}}};
constexpr Names<Backend, 4> kBackend{
    {{Backend::raster, "raster"}, {Backend::ray, "ray"}, {Backend::path, "path"}, {Backend::radiosity, "radiosity"}}};
constexpr Names<CullMode, 2> kCull{{{CullMode::none, "none"}, {CullMode::back, "back"}}};
constexpr Names<PathBrdf, 2> kPathBrdf{{{PathBrdf::physical, "physical"}, {PathBrdf::lecture, "lecture"}}};
constexpr Names<Accelerator, 3> kAccelerator{
    {{Accelerator::automatic, "auto"}, {Accelerator::embree, "embree"}, {Accelerator::bvh, "bvh"}}};
constexpr Names<OutputEncoding, 2> kOutput{{{OutputEncoding::srgb, "srgb"}, {OutputEncoding::linear, "linear"}}};

template <class Enum, std::size_t N>
std::string_view name_of(const Names<Enum, N>& names, Enum value) {
  for (const auto& [e, s] : names)
    if (e == value) return s;
  return "?";
}

template <class Enum, std::size_t N>
std::optional<Enum> value_of(const Names<Enum, N>& names, std::string_view text) {
  for (const auto& [e, s] : names)
    if (s == text) return e;
  return std::nullopt;
}

}  // namespace

std::string_view to_string(LightingModel m) { return name_of(kLighting, m); }
std::string_view to_string(ShadingModel m) { return name_of(kShading, m); }
std::string_view to_string(Backend b) { return name_of(kBackend, b); }
std::string_view to_string(CullMode c) { return name_of(kCull, c); }
std::string_view to_string(OutputEncoding e) { return name_of(kOutput, e); }
std::string_view to_string(PathBrdf b) { return name_of(kPathBrdf, b); }
std::string_view to_string(Accelerator a) { return name_of(kAccelerator, a); }
std::vector<std::string> lighting_model_names() {
  std::vector<std::string> names;
  for (const auto& [model, name] : kLighting) names.emplace_back(name);
  return names;
}

std::optional<LightingModel> parse_lighting_model(std::string_view s) { return value_of(kLighting, s); }
std::optional<ShadingModel> parse_shading_model(std::string_view s) { return value_of(kShading, s); }
std::optional<Backend> parse_backend(std::string_view s) { return value_of(kBackend, s); }
std::optional<CullMode> parse_cull_mode(std::string_view s) { return value_of(kCull, s); }
std::optional<OutputEncoding> parse_output_encoding(std::string_view s) { return value_of(kOutput, s); }
std::optional<PathBrdf> parse_path_brdf(std::string_view s) { return value_of(kPathBrdf, s); }
std::optional<Accelerator> parse_accelerator(std::string_view s) { return value_of(kAccelerator, s); }

}  // namespace shadelab
