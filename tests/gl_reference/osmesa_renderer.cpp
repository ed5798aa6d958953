// tests/gl_reference/osmesa_renderer.cpp — draws a shadelab Scene through Mesa's fixed-function
// OpenGL 1.x pipeline (OSMesa), exactly as a legacy program would.
#include "osmesa_renderer.hpp"

#include <stdexcept>
#include <variant>

#include <GL/osmesa.h>
#include <GL/gl.h>

namespace shadelab::test {
namespace {

void set_vec3(GLenum face_or_light, GLenum pname, Vec3 v, bool light) {
  const GLfloat values[4] = {v.x, v.y, v.z, 1.0f};
  if (light) glLightfv(face_or_light, pname, values);
  else glMaterialfv(face_or_light, pname, values);
}

void set_material(GLenum face, const SurfaceMaterial& m) {
  set_vec3(face, GL_AMBIENT, m.ambient, false);
  set_vec3(face, GL_DIFFUSE, m.diffuse, false);
  set_vec3(face, GL_SPECULAR, m.specular, false);
  set_vec3(face, GL_EMISSION, m.emission, false);
  glMaterialf(face, GL_SHININESS, m.shininess);
}

// Called with the view matrix on GL_MODELVIEW: GL transforms GL_POSITION by the whole modelview and
// GL_SPOT_DIRECTION by its upper 3×3 at the time of the call, so world-space values given here end
// up in eye space exactly as shadelab's world-space lights do.
void set_light(GLenum id, const GlLight& l) {
  glEnable(id);
  const GLfloat position[4] = {l.position.x, l.position.y, l.position.z, l.position.w};
  glLightfv(id, GL_POSITION, position);
  set_vec3(id, GL_AMBIENT, l.ambient, true);
  set_vec3(id, GL_DIFFUSE, l.diffuse, true);
  set_vec3(id, GL_SPECULAR, l.specular, true);
  glLightf(id, GL_CONSTANT_ATTENUATION, l.attenuation.x);
  glLightf(id, GL_LINEAR_ATTENUATION, l.attenuation.y);
  glLightf(id, GL_QUADRATIC_ATTENUATION, l.attenuation.z);
  const GLfloat direction[3] = {l.spot_direction.x, l.spot_direction.y, l.spot_direction.z};
  glLightfv(id, GL_SPOT_DIRECTION, direction);
  glLightf(id, GL_SPOT_EXPONENT, l.spot_exponent);
  glLightf(id, GL_SPOT_CUTOFF, l.spot_cutoff);
}

}  // namespace

Image GlFrame::to_image() const {
  Image image(width, height);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = Vec3(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]) / 255.0f;
  return image;
}

OffscreenGl::OffscreenGl(int width, int height)
    : buffer_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!context) throw std::runtime_error("OSMesaCreateContextExt failed");
  if (!OSMesaMakeCurrent(context, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(context);
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
  context_ = context;
}

OffscreenGl::~OffscreenGl() { OSMesaDestroyContext(static_cast<OSMesaContext>(context_)); }

void draw_scene_gl(const Scene& scene, const RenderSettings& settings, GlShadeModel shade_model) {
  const int width = settings.width, height = settings.height;
  glViewport(0, 0, width, height);
  glClearColor(settings.background.x, settings.background.y, settings.background.z, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DITHER);  // GL enables dithering by default; say that we want none
  glShadeModel(shade_model == GlShadeModel::flat ? GL_FLAT : GL_SMOOTH);
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);

  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const Mat4 projection = scene.camera.projection(aspect);
  const Mat4 view = scene.camera.view();
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(&projection[0][0]);  // GLM is column-major, as glLoadMatrixf wants
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(&view[0][0]);

  glEnable(GL_LIGHTING);
  glEnable(GL_NORMALIZE);
  const GLfloat global_ambient[4] = {settings.ambient.x, settings.ambient.y, settings.ambient.z, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global_ambient);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, settings.local_viewer ? GL_TRUE : GL_FALSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, settings.two_sided ? GL_TRUE : GL_FALSE);
  int next_light = 0;
  for (const Light& light : scene.lights) {
    if (!light.enabled) continue;
    const auto* gl_light = std::get_if<GlLight>(&light.source);
    if (!gl_light) throw std::invalid_argument("draw_scene_gl: only GlLights have an OpenGL equivalent");
    if (next_light >= 8) throw std::invalid_argument("draw_scene_gl: OpenGL 1.x has 8 lights");
    set_light(static_cast<GLenum>(GL_LIGHT0 + next_light++), *gl_light);
  }

  for (const Object& object : scene.objects) {
    const Mesh& mesh = scene.meshes.at(object.mesh);
    const Material& material = scene.materials.at(object.material);
    set_material(settings.two_sided ? GL_FRONT : GL_FRONT_AND_BACK, material.front);
    if (settings.two_sided) set_material(GL_BACK, material.back);
    glPushMatrix();
    glMultMatrixf(&object.transform[0][0]);
    glBegin(GL_TRIANGLES);
    for (const std::uint32_t index : mesh.indices) {
      const Vec3 n = mesh.normals.at(index);
      const Vec3 p = mesh.positions.at(index);
      glNormal3f(n.x, n.y, n.z);
      glVertex3f(p.x, p.y, p.z);
    }
    glEnd();
    glPopMatrix();
  }
}

GlFrame render_with_osmesa(const Scene& scene, const RenderSettings& settings, GlShadeModel shade_model) {
  const int width = settings.width, height = settings.height;
  OffscreenGl gl(width, height);
  GlFrame frame;
  frame.width = width;
  frame.height = height;
  frame.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  frame.version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  draw_scene_gl(scene, settings, shade_model);
  glFinish();

  // OSMesa's buffer (OSMESA_Y_UP, the default) has row 0 at the bottom; shadelab's row 0 is the top.
  std::vector<GLfloat> depth(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  if (glGetError() != GL_NO_ERROR) throw std::runtime_error("OpenGL reported an error while rendering");
  const std::vector<std::uint8_t>& buffer = gl.rgba();
  frame.rgb.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  frame.depth.resize(depth.size());
  for (int y = 0; y < height; ++y) {
    const std::size_t gl_row = static_cast<std::size_t>(height - 1 - y) * static_cast<std::size_t>(width);
    const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < 3; ++c) frame.rgb[3 * (row + x) + c] = buffer[4 * (gl_row + x) + c];
      frame.depth[row + x] = depth[gl_row + x];
    }
  }
  return frame;
}

}  // namespace shadelab::test
