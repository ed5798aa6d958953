// Numbers a double holds but single precision cannot keep apart: refused with the field that is at fault,
// instead of a black picture with exit code 0.
#include <gtest/gtest.h>

#include <string>

#include "shadelab/core/error.hpp"
#include "shadelab/render/render.hpp"
#include "shadelab/scene/load.hpp"

namespace shadelab {
namespace {

// The InputError of validating `json` as a scene ("" when valid).
std::string refusal(const std::string& json) {
  try {
    validate_scene(parse_scene_json(json, "n.json"));
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

const std::string kCube = R"("objects": [{"primitive": "cube"}])";

TEST(DegenerateNumbers, ACameraThatFloatCannotHoldIsRefusedByItsField) {
  EXPECT_EQ(refusal("{" + kCube + "}"), "");
  EXPECT_NE(refusal(R"({"camera": {"near": 1e-45, "far": 10}, )" + kCube + "}").find("n.json: camera.near:"), std::string::npos);
  EXPECT_NE(refusal(R"({"camera": {"near": 1e-6, "far": 1e6}, )" + kCube + "}").find("far/near at most 1e9"), std::string::npos);
  EXPECT_NE(refusal(R"({"camera": {"up": [0, 1e-45, 0]}, )" + kCube + "}").find("n.json: camera.up:"), std::string::npos);
  EXPECT_NE(refusal(R"({"camera": {"eye": [0, 5, 0], "target": [0, 0, 0], "up": [0, 1, 0]}, )" + kCube + "}")
                .find("parallel to the view direction"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"camera": {"eye": [1, 1, 1], "target": [1, 1, 1.0000000001]}, )" + kCube + "}")
                .find("camera: expected the eye and the target at different points"),
            std::string::npos);
}

TEST(DegenerateNumbers, PositionsPastTheFloatRangeAreRefused) {
  const std::string big = R"({"objects": [{"primitive": "cube", "transform": {"scale": [3.4e38, 3.4e38, 3.4e38]}}]})";
  EXPECT_NE(refusal(big).find("n.json: objects: the objects reach 3.4e+38 from the origin"), std::string::npos) << refusal(big);
  EXPECT_EQ(refusal(R"({"objects": [{"primitive": "cube", "transform": {"scale": [1e17, 1e17, 1e17]}}]})"), "");
}

}  // namespace
}  // namespace shadelab
