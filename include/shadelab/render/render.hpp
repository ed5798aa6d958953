// shadelab/render/render.hpp — render(scene, settings) -> linear Image; orchestration only.
#pragma once

#include "shadelab/image/image.hpp"
#include "shadelab/scene/scene.hpp"

namespace shadelab {

// Checks the settings (image size, finite values) and runs the chosen back end. Throws InputError
// for settings a user got wrong.
Image render(const Scene& scene, const RenderSettings& settings);

// Throws InputError when `settings` cannot be rendered (size out of range, a NaN, ...).
void validate_settings(const RenderSettings& settings);

// Throws InputError when the scene has nothing to draw (no object with a triangle: a scene file of {}, or of
// empty objects, is the same mistake as a model file without faces), when its objects' positions overflow
// single precision, or when its camera is degenerate in single precision (validate_camera).
void validate_scene(const Scene& scene);
void validate_camera(const Scene& scene);

}  // namespace shadelab
