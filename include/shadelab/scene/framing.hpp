// shadelab/scene/framing.hpp — pointing a camera at a scene nobody set one up for: the view direction
// (azimuth and elevation, or a named view) and the fit that makes the model fill the picture.
//
// Conventions (world +Y up, right-handed): azimuth turns around +Y from +Z toward +X, elevation rises
// above the XZ plane, both in degrees; the eye sits in that direction from the model. The picture's
// right is (cos az, 0, −sin az), so front, top and bottom all keep +X to the right, and its up is
// what remains. Named views: front looks from +Z toward −Z (az 0, el 0); back from −Z (az 180);
// right from +X (az 90); left from −X (az −90); top from +Y down, up = −Z (el 90); bottom from −Y up,
// up = +Z (el −90); iso az 45, el 35.264 (atan(1/√2): the cube's diagonal).
#pragma once

#include <optional>
#include <string_view>

#include "shadelab/core/math.hpp"
#include "shadelab/scene/scene.hpp"

namespace shadelab {

struct ViewDirection {
  double azimuth = 35.0;    // degrees around +Y, from +Z toward +X
  double elevation = 25.0;  // degrees above the XZ plane, −90..90
};

// The default: from the front-right, a little above.
inline constexpr ViewDirection kThreeQuarterView{35.0, 25.0};

// The fraction of the picture's width or height the framed model spans along the tighter axis: 5%
// of the picture is left empty on each side, so the extreme vertices land at |NDC| = 0.9.
inline constexpr double kFramingFill = 0.9;

// "front", "back", "left", "right", "top", "bottom", "iso"; nullopt for anything else.
std::optional<ViewDirection> named_view(std::string_view name);
// The names named_view accepts, for messages: "front, back, left, right, top, bottom, iso".
std::string_view named_view_list();

// The camera's orthonormal frame for a direction: `to_eye` from the model toward the eye, `right`
// and `up` the picture's axes.
struct ViewFrame {
  DVec3 to_eye, right, up;
};
ViewFrame view_frame(const ViewDirection& direction);

// Places scene.camera looking from `direction` so that every vertex of every object projects inside
// the picture with the kFramingFill margin, touching it on the tighter axis, and the projected
// extent is centred in the picture (the target shifts off the bounds' centre where the model is
// lopsided). Near and far hug the model. Keeps the camera's projection: a perspective camera keeps
// fov_y and moves; an orthographic one gets the height that fits. `aspect` (width/height) defaults to
// the scene settings'. A scene without geometry keeps its camera.
void frame_camera(Scene& scene, const ViewDirection& direction = kThreeQuarterView,
                  std::optional<double> aspect = std::nullopt);

}  // namespace shadelab
