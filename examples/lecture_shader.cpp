// examples/lecture_shader.cpp — a user's own vertex and pixel shader in the shadelab pipeline.
//
// The lecture's shader pair: the vertex shader transforms the position by the model-view-projection
// matrix and the normal by the inverse transpose (the normal matrix); the pixel shader builds the light
// and half vectors and evaluates diffuse N·L and specular (N·H)^32. Here it is made into a cel shader
// (diffuse quantised to three bands, a hard highlight) to show that the stage is really the user's.
//
//   build/examples/lecture_shader out.png
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>

#include "shadelab/core/error.hpp"

#include "shadelab/core/transform.hpp"
#include "shadelab/image/io.hpp"
#include "shadelab/raster/pipeline.hpp"
#include "shadelab/scene/load.hpp"

using namespace shadelab;

struct LectureShader {
  static constexpr int varying_count = 6;  // world position (3), world normal (3)

  // Uniforms are plain members.
  Mat4 model_view_projection;
  Mat4 model;
  Mat3 normal_matrix;  // (M3x3^-1)^T
  Vec3 light_position, eye, colour;

  // Vertex shader: clip-space position out, varyings for the pixel shader.
  Vec4 vertex(const VertexInput& in, Varyings<6>& out) const {
    out.set(0, Vec3(model * Vec4(in.position, 1.0f)));
    out.set(3, normal_matrix * in.normal);
    return model_view_projection * Vec4(in.position, 1.0f);
  }

  // Pixel shader: the interpolated varyings in, a colour out.
  Vec3 fragment(const Varyings<6>& in, const FragmentContext&) const {
    const Vec3 p = in.vec3(0);
    const Vec3 n = glm::normalize(in.vec3(3));  // interpolated normals are renormalised
    const Vec3 l = glm::normalize(light_position - p);
    const Vec3 h = glm::normalize(l + glm::normalize(eye - p));
    const float diffuse = glm::max(glm::dot(n, l), 0.0f);
    const float specular = diffuse > 0.0f ? std::pow(glm::max(glm::dot(n, h), 0.0f), 32.0f) : 0.0f;
    const float band = diffuse > 0.6f ? 1.0f : diffuse > 0.2f ? 0.6f : 0.3f;
    return colour * band + Vec3(specular > 0.5f ? 0.6f : 0.0f);
  }
};

// Renders the showcase through LectureShader into `output`.
void render_lecture_shader(const std::string& output) {
  image_format_for(output);  // a file name the writer would refuse fails before the render
  const Scene scene = make_builtin_scene("showcase");
  const int width = 640, height = 480;
  RenderTarget target(width, height, scene.settings.background);
  const Mat4 view_projection = scene.camera.projection(float(width) / float(height)) * scene.camera.view();
  for (const Object& object : scene.objects) {
    const LectureShader shader{view_projection * object.transform, object.transform, normal_matrix(object.transform),
                               Vec3(-3.0f, 5.0f, 4.0f), scene.camera.eye,
                               scene.materials[object.material].front.diffuse};
    draw(shader, view_of(scene.meshes[object.mesh]), target);
  }
  write_image(output, target.colour);
}

// The arguments are handled as the shadelab command handles its own: --help prints the usage and
// exits 0; a mistake (an unknown flag, a second file, a file the image writer refuses) is one line
// and exit code 2.
int main(int argc, char** argv) {
  CLI::App app{"lecture_shader — the lecture's vertex and pixel shader pair, made into a cel shader,\n"
               "renders the showcase scene through the shadelab rasterizer."};
  std::string output = "lecture_shader.png";
  app.add_option("output", output, "output image: .png, .ppm, .pfm or .exr (default: lecture_shader.png)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "lecture_shader: %s (see lecture_shader --help)\n", e.what());
    return 2;
  }
  try {
    render_lecture_shader(output);
  } catch (const InputError& e) {
    std::fprintf(stderr, "lecture_shader: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lecture_shader: internal error: %s\n", e.what());
    return 1;
  }
  std::printf("wrote %s\n", output.c_str());
}
