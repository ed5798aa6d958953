// A model file's materials and images joining a scene: embedded images renumbered, texture paths
// written on Windows found, textures a model names but does not ship left out with a warning.
#include <gtest/gtest.h>

#include <fstream>

#include "shadelab/image/io.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/scene/load.hpp"
#include "support/support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace shadelab;

TEST(AdoptModelMaterials, EmbeddedImagesAreRenumberedAcrossModels) {
  Scene scene;
  for (int model_index = 0; model_index < 2; ++model_index) {
    ModelData model;
    model.embedded_textures = {Image(2, 2, Vec3(0.1f * static_cast<float>(model_index))), Image(1, 1)};
    Material m;
    m.name = "m";
    m.front.diffuse_map = "embedded:1";
    m.back = m.front;
    model.materials.push_back(m);
    const std::uint32_t first = adopt_model_materials(scene, model, "model.glb");
    EXPECT_EQ(first, static_cast<std::uint32_t>(model_index));
  }
  ASSERT_EQ(scene.images.size(), 4u);
  EXPECT_EQ(scene.materials[0].front.diffuse_map, "embedded:1");
  EXPECT_EQ(scene.materials[1].front.diffuse_map, "embedded:3");  // the second model's image 1
  EXPECT_EQ(scene.materials[1].back.diffuse_map, "embedded:3");
  EXPECT_TRUE(scene.warnings.empty());
}

TEST(AdoptModelMaterials, WindowsPathsAreFoundAndMissingMapsAreAWarning) {
  const fs::path dir = test::output_dir();
  write_image((dir / "bricks.png").string(), Image(4, 4, Vec3(0.5f, 0.2f, 0.1f)));
  std::ofstream(dir / "quad.mtl") << "newmtl wall\nKd 1 1 1\nmap_Kd .\\bricks.png\n"
                                     "newmtl lost\nKd 1 1 1\nmap_Kd missing.png\n";
  std::ofstream(dir / "quad.obj") << "mtllib quad.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                     "usemtl wall\nf 1/1 2/2 3/3\nusemtl lost\nf 1/1 3/3 4/4\n";
  const Scene scene = scene_from_model((dir / "quad.obj").string());
  bool found_wall = false, found_lost = false;
  for (const Material& m : scene.materials) {
    if (m.name == "wall") {
      found_wall = true;
      EXPECT_EQ(fs::path(m.front.diffuse_map), (dir / "bricks.png").lexically_normal());
    }
    if (m.name == "lost") {
      found_lost = true;
      EXPECT_TRUE(m.front.diffuse_map.empty());
    }
  }
  EXPECT_TRUE(found_wall && found_lost);
  int warnings = 0;
  for (const std::string& w : scene.warnings) warnings += w.find("missing.png") != std::string::npos;
  EXPECT_EQ(warnings, 1) << "one warning, not one per side";
  // And it renders (the lost map is simply not there).
  RenderSettings settings = scene.settings;
  settings.width = settings.height = 16;
  EXPECT_NO_THROW(render(scene, settings));
}

TEST(AdoptModelMaterials, AGlbsEmbeddedTextureIsRendered) {
  const std::string path = "/usr/share/assimp/models/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb";
  if (!fs::exists(path)) GTEST_SKIP() << "assimp-testmodels is not installed";
  const Scene scene = scene_from_model(path);
  ASSERT_EQ(scene.images.size(), 1u);
  RenderSettings settings = scene.settings;
  settings.width = settings.height = 64;
  const Image image = render(scene, settings);
  // The texture is a blue and green logo on white: both a bluish and a greenish pixel appear.
  bool blue = false, green = false;
  for (const Vec3& p : image.pixels) {
    blue |= p.z > 1.5f * p.x && p.z > 0.1f;
    green |= p.y > 1.5f * p.x && p.y > 1.2f * p.z && p.y > 0.1f;
  }
  EXPECT_TRUE(blue && green) << "the embedded texture is applied";
}

}  // namespace
