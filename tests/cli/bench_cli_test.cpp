// `shadelab bench` through the real binary: the named workloads' table, one scene's report and its
// JSON object (parsed), and one clear line with exit code 2 for each mistake.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/support.hpp"

namespace {

using shadelab::test::expect_clean_failure;
using shadelab::test::quote;
using shadelab::test::run_shadelab;

TEST(CliBench, TableOfNamedWorkloads) {
  const auto r = run_shadelab("bench --quick --frames 1 --warmups 0 --width 64 --height 48");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("median ms"), std::string::npos) << r.output;
  for (const char* workload : {"showcase, blinn-phong + phong, raster, all threads", "cornell, blinn-phong + phong, ray",
                               "torus 10k, 1 light, gl + gouraud, raster, 1 thread",
                               "torus 10k, 8 lights, gl + phong, raster, all threads",
                               "torus 10k, 8 lights, gl + gouraud, ray + shadows, all threads"})
    EXPECT_NE(r.output.find(workload), std::string::npos) << workload << "\n" << r.output;
  EXPECT_EQ(r.output.find("torus 1M"), std::string::npos) << "--quick runs the 10k torus only";
}

// `bench SCENE --json`: one object with the frame times, the load and preparation times and the memory.
TEST(CliBench, SceneJson) {
  const std::string scene = quote(shadelab::test::data_path("../../bench/scenes/torus-8L-10k.json").lexically_normal().string());
  for (const char* backend : {"raster", "ray"}) {
    const auto r = run_shadelab("bench " + scene + " --frames 3 --warmups 1 --width 160 --height 90 --json --backend " + backend);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const nlohmann::json j = nlohmann::json::parse(r.output);  // nothing but the object on stdout
    ASSERT_TRUE(j.is_object()) << r.output;
    const auto& f = j.at("frame_ms");
    for (const char* key : {"median", "min", "max"}) ASSERT_TRUE(f.at(key).is_number()) << key;
    EXPECT_GT(f.at("min").get<double>(), 0.0);
    EXPECT_LE(f.at("min").get<double>(), f.at("median").get<double>());
    EXPECT_LE(f.at("median").get<double>(), f.at("max").get<double>());
    for (const char* key : {"load_ms", "prepare_ms", "peak_rss_mb"}) {
      ASSERT_TRUE(j.at(key).is_number()) << key;
      EXPECT_GT(j.at(key).get<double>(), 0.0) << key;
    }
    EXPECT_EQ(j.at("triangles").get<int>(), 10000);
    EXPECT_EQ(j.at("width").get<int>(), 160);
    EXPECT_EQ(j.at("height").get<int>(), 90);
    EXPECT_EQ(j.at("frames").get<int>(), 3);
    EXPECT_EQ(j.at("backend").get<std::string>(), backend);
    EXPECT_EQ(j.at("lighting").get<std::string>(), "gl");
  }
  // A built-in scene and a model file work too; the text report names the frame and the preparation.
  const auto text = run_shadelab("bench spheres --frames 1 --width 64 --height 48");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("frame "), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("prepare "), std::string::npos) << text.output;
  const auto model = run_shadelab("bench " + quote(shadelab::test::data_path("models/octahedron.obj").string()) +
                                  " --frames 1 --width 32 --height 32 --json");
  ASSERT_EQ(model.exit_code, 0) << model.output;
  EXPECT_EQ(nlohmann::json::parse(model.output).at("triangles").get<int>(), 8);
}

TEST(CliBench, MistakesAreOneLine) {
  expect_clean_failure(run_shadelab("bench --frames 0"), "--frames");
  expect_clean_failure(run_shadelab("bench --repetitions 0"), "--frames");  // the old name of --frames
  expect_clean_failure(run_shadelab("bench spheres --backend nope"), "--backend");
  expect_clean_failure(run_shadelab("bench spheres --threads -1"), "--threads");
  expect_clean_failure(run_shadelab("bench spheres --bogus"), "--bogus");
  expect_clean_failure(run_shadelab("bench no_such_scene.json --json"), "no_such_scene.json");
}

}  // namespace
