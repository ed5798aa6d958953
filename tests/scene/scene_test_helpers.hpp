// tests/scene/scene_test_helpers.hpp — small comparisons shared by the scene tests.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "shadelab/core/error.hpp"
#include "shadelab/core/math.hpp"

namespace shadelab::test {

inline ::testing::AssertionResult near_vec(Vec3 actual, Vec3 expected, float tolerance = 1e-6f) {
  if (glm::all(glm::lessThanEqual(glm::abs(actual - expected), Vec3(tolerance)))) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "(" << actual.x << ", " << actual.y << ", " << actual.z << ") != expected ("
                                       << expected.x << ", " << expected.y << ", " << expected.z << ")";
}

inline ::testing::AssertionResult near_vec(Vec2 actual, Vec2 expected, float tolerance = 1e-6f) {
  if (glm::all(glm::lessThanEqual(glm::abs(actual - expected), Vec2(tolerance)))) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "(" << actual.x << ", " << actual.y << ") != expected (" << expected.x << ", "
                                       << expected.y << ")";
}

// Runs `load`, expecting an InputError whose where() is `where` and whose message contains `fragment`.
template <class Load>
::testing::AssertionResult throws_input_error(Load&& load, const std::string& where, const std::string& fragment) {
  try {
    load();
  } catch (const InputError& e) {
    if (e.where() != where)
      return ::testing::AssertionFailure() << "where() is \"" << e.where() << "\", expected \"" << where << "\"; error: " << e.what();
    if (e.message().find(fragment) == std::string::npos)
      return ::testing::AssertionFailure() << "message lacks \"" << fragment << "\": " << e.what();
    return ::testing::AssertionSuccess() << e.what();
  }
  return ::testing::AssertionFailure() << "no InputError thrown";
}

}  // namespace shadelab::test
