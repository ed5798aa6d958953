// tests/gl_reference/osmesa_renderer.hpp — a shadelab Scene drawn by Mesa's own fixed-function
// OpenGL (OSMesa, off-screen), the reference the `gl` lighting model is held to.
//
// Owns only the translation Scene → glLight/glMaterial/glBegin calls. It reads the scene's
// GlLights directly (not shadelab's ShadingLight conversion), so the reference shares no lighting
// code with what it checks.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shadelab/image/image.hpp"
#include "shadelab/scene/scene.hpp"
#include "shadelab/scene/settings.hpp"

namespace shadelab::test {

enum class GlShadeModel { smooth, flat };  // GL_SMOOTH, GL_FLAT

struct GlFrame {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // 3 bytes a pixel, row 0 = the top (flipped from GL's bottom-up)
  std::vector<float> depth;       // window-space depth in [0,1] (1 = cleared), row 0 = the top
  std::string renderer;           // glGetString(GL_RENDERER), e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version;            // glGetString(GL_VERSION)

  // The framebuffer as an image of the stored values v/255 (so writing it "linear" gives GL's bytes).
  Image to_image() const;
};

// An OSMesa context drawing into its own RGBA8 buffer (24-bit depth), current from construction to
// destruction. Throws std::runtime_error if OSMesa cannot make one.
class OffscreenGl {
 public:
  OffscreenGl(int width, int height);
  ~OffscreenGl();
  OffscreenGl(const OffscreenGl&) = delete;
  OffscreenGl& operator=(const OffscreenGl&) = delete;
  // GL's buffer as OSMesa keeps it: 4 bytes a pixel, row 0 at the bottom.
  const std::vector<std::uint8_t>& rgba() const { return buffer_; }

 private:
  void* context_ = nullptr;  // OSMesaContext
  std::vector<std::uint8_t> buffer_;
};

// Sets the whole fixed-function state for `scene` and `settings` in the current context and draws
// every object with glBegin(GL_TRIANGLES) in index order (so GL_FLAT's provoking vertex is each
// triangle's last). Every enabled light must be a GlLight (GL_LIGHT0..7, at most 8).
void draw_scene_gl(const Scene& scene, const RenderSettings& settings, GlShadeModel shade_model);

// Renders every object of `scene` with settings' size, background, global ambient, local viewer and
// two-sided mode. Every enabled light must be a GlLight (GL_LIGHT0..7, at most 8). Throws
// std::runtime_error if OSMesa cannot make a context.
GlFrame render_with_osmesa(const Scene& scene, const RenderSettings& settings, GlShadeModel shade_model);

}  // namespace shadelab::test
