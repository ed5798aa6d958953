// tests/tools/compare_test.cpp — contact sheets: each tile is the render of its own settings, pixel for
// pixel; the grid's shape follows the axes; --vary edits what it names and refuses what does not exist.
#include <string>

#include <gtest/gtest.h>

#include "shadelab/core/error.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/scene/load.hpp"
#include "shadelab/tools/compare.hpp"

namespace shadelab {
namespace {

Scene small_spheres() { return make_builtin_scene("spheres"); }

RenderSettings tile_settings(const Scene& scene) {
  RenderSettings s = scene.settings;
  s.width = 48;
  s.height = 27;
  return s;
}

// Three axes: lighting as rows; shading × shininess flattened into the columns, shininess fastest. Each
// tile is compared with render() of a scene edited here by hand, not through the axes' own edits.
TEST(ContactSheet, EveryTileIsTheRenderOfItsSettingsPixelForPixel) {
  const Scene scene = small_spheres();
  const RenderSettings settings = tile_settings(scene);
  const std::vector<LightingModel> lighting{LightingModel::phong, LightingModel::gl};
  const std::vector<ShadingModel> shading{ShadingModel::gouraud, ShadingModel::phong};
  const std::vector<float> shininess{5.0f, 80.0f};
  const std::vector<CompareAxis> axes{lighting_axis(lighting), shading_axis(shading),
                                      parse_vary("material.shininess=5,80", scene)};
  const ContactSheet sheet = make_contact_sheet(scene, settings, axes);
  EXPECT_EQ(sheet.rows, 2);
  EXPECT_EQ(sheet.columns, 4);
  ASSERT_EQ(sheet.tiles.size(), 8u);
  EXPECT_EQ(sheet.tiles[1].label, "phong \u00B7 gouraud \u00B7 shininess 80");
  for (const SheetTile& tile : sheet.tiles) {
    Scene edited = scene;
    RenderSettings s = settings;
    s.lighting = lighting[tile.values[0]];
    s.shading = shading[tile.values[1]];
    for (Material& m : edited.materials) m.front.shininess = m.back.shininess = shininess[tile.values[2]];
    const Image alone = render(edited, s);
    const Image cut = tile_image(sheet, tile);
    ASSERT_EQ(cut.pixels.size(), alone.pixels.size());
    long differing = 0;
    for (std::size_t i = 0; i < cut.pixels.size(); ++i) differing += cut.pixels[i] != alone.pixels[i];
    EXPECT_EQ(differing, 0) << tile.label;
  }
  // The rows' tiles stack, the columns' tiles line up, and none overlaps another.
  EXPECT_EQ(sheet.tiles[0].y, sheet.tiles[3].y);
  EXPECT_GE(sheet.tiles[4].y, sheet.tiles[0].y + settings.height);
  EXPECT_GE(sheet.tiles[1].x, sheet.tiles[0].x + settings.width);
  EXPECT_LE(sheet.tiles.back().x + settings.width, sheet.image.width);
  EXPECT_LE(sheet.tiles.back().y + settings.height, sheet.image.height);
}

TEST(ContactSheet, ALightAxisMovesTheLightAndOneAxisIsOneRow) {
  const Scene scene = small_spheres();
  const RenderSettings settings = tile_settings(scene);
  const CompareAxis axis = parse_vary("light[0].position=0,4,2;-3,1,2", scene);
  ASSERT_EQ(axis.values.size(), 2u);
  EXPECT_EQ(axis.values[1].label, "position (-3, 1, 2)");
  const ContactSheet sheet = make_contact_sheet(scene, settings, {axis});
  EXPECT_EQ(sheet.rows, 1);
  EXPECT_EQ(sheet.columns, 2);
  Scene moved = scene;
  std::visit(
      [](auto& light) {
        if constexpr (requires { light.position = Vec3(0.0f); }) light.position = Vec3(-3, 1, 2);
      },
      moved.lights[0].source);
  const Image alone = render(moved, settings), cut = tile_image(sheet, sheet.tiles[1]);
  EXPECT_EQ(alone.pixels, cut.pixels);
  EXPECT_NE(tile_image(sheet, sheet.tiles[0]).pixels, cut.pixels) << "the two positions light differently";
}

TEST(ContactSheet, VaryRefusesWhatTheSceneDoesNotHave) {
  const Scene scene = small_spheres();
  for (const char* bad : {"material.shininess", "material.glow=1", "material[99].shininess=5", "light.position=0,1,2",
                          "light[0].position=0,1", "light[0].position=0,1,x", "light[99].power=5", "light[0].intensity=2",
                          "camera.fov=30", "material.shininess=-1", "material[x].diffuse=1,0,0"}) {
    try {
      parse_vary(bad, scene);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--vary"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(parse_vary("material[0].diffuse=1,0,0;0,1,0;0,0,1", scene).values.size(), 3u);
  EXPECT_EQ(parse_vary("material.shininess=5;20;80", scene).values.size(), 3u);
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

// Labels longer than a tile are shortened to fit it: nothing is drawn in the gaps between the columns'
// labels, and every column has its label.
TEST(ContactSheet, ColumnLabelsStayAboveTheirColumns) {
  const Scene scene = small_spheres();
  const RenderSettings settings = tile_settings(scene);
  const std::vector<CompareAxis> axes{shading_axis({ShadingModel::gouraud, ShadingModel::phong}),
                                      parse_vary("light[0].position=10.125,20.25,30.5;1,2,3;-4,5,6", scene)};
  const ContactSheet sheet = make_contact_sheet(scene, settings, axes);
  const Vec3 margin = sheet.image.at(sheet.image.width - 1, sheet.column_labels_y);
  for (int c = 0; c < sheet.columns; ++c) {
    const SheetTile& tile = sheet.tiles[static_cast<std::size_t>(c)];
    bool inked = false;
    for (int y = sheet.column_labels_y; y < tile.y; ++y) {
      for (int x = tile.x; x < tile.x + sheet.tile_width; ++x) inked |= sheet.image.at(x, y) != margin;
      for (int x = tile.x - 2; x < tile.x; ++x) EXPECT_EQ(sheet.image.at(x, y), margin) << "gap left of column " << c;
    }
    EXPECT_TRUE(inked) << "column " << c << " has its label";
  }
}

}  // namespace
}  // namespace shadelab
