// src/scene/json_reader.hpp — reading a scene file's JSON with its path in hand (private to scene/).
//
// A JsonNode is one value of the parsed document together with its JSON path ("lights[2].position")
// and the file it came from, so that every check a section makes can fail with
// InputError(file, path, "expected ..."). The section parsers (scene_json*.cpp) only ever read
// through it; nothing here knows what a camera or a light is.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "shadelab/core/error.hpp"
#include "shadelab/core/math.hpp"

namespace shadelab::json {

// Parses `text` (the contents of `file`); a syntax error becomes an InputError at "line L, column C".
nlohmann::json parse_document(const std::string& text, const std::string& file);

// "line L, column C" of byte offset `byte` (0-based) in `text`.
std::string line_and_column(const std::string& text, std::size_t byte);

class JsonNode {
 public:
  JsonNode(const nlohmann::json& value, std::string path, const std::string& file)
      : value_(&value), path_(std::move(path)), file_(&file) {}

  const std::string& path() const { return path_; }
  const std::string& file() const { return *file_; }
  const nlohmann::json& raw() const { return *value_; }

  // An InputError at this node's path.
  [[noreturn]] void fail(const std::string& what) const;

  // ---- objects --------------------------------------------------------------------------------
  bool is_object() const { return value_->is_object(); }
  // Fails unless this is an object whose keys are all in `allowed`; `what` names the object in the
  // message ("a point light"). Returns *this for chaining.
  const JsonNode& expect_object(std::initializer_list<std::string_view> allowed, std::string_view what) const;
  const JsonNode& expect_object(const std::vector<std::string_view>& allowed, std::string_view what) const;
  bool has(std::string_view key) const;
  // The member `key` (which must exist).
  JsonNode at(std::string_view key) const;
  // The member `key`, or nothing when absent.
  std::optional<JsonNode> find(std::string_view key) const;
  // Every member, in the document's key order (sorted by name).
  std::vector<std::pair<std::string, JsonNode>> members() const;

  // ---- arrays ---------------------------------------------------------------------------------
  std::vector<JsonNode> elements() const;  // fails unless an array

  // ---- values ---------------------------------------------------------------------------------
  // A finite number, as float (values beyond float's range are refused too).
  float number() const;
  // A number in [lo, hi].
  float number_in(float lo, float hi) const;
  // A number > 0.
  float positive() const;
  // A number >= 0.
  float non_negative() const;
  // An integer in [lo, hi] (a float with an integral value counts).
  std::int64_t integer_in(std::int64_t lo, std::int64_t hi) const;
  bool boolean() const;
  std::string string() const;
  // A string that is one of `choices`; the error lists them.
  std::string one_of(std::initializer_list<std::string_view> choices) const;
  // Exactly `n` finite numbers.
  std::vector<float> numbers(std::size_t n) const;
  Vec2 vec2() const;
  Vec3 vec3() const;
  Vec4 vec4() const;
  // Three numbers, each >= 0.
  Vec3 color() const;
  // Three numbers, not all zero.
  Vec3 direction() const;

 private:
  std::string child_path(std::string_view key) const;
  std::string type_name() const;

  const nlohmann::json* value_;
  std::string path_;
  const std::string* file_;
};

// "a, b, c" — the allowed values or keys, for messages.
std::string join(std::initializer_list<std::string_view> items);
std::string join(const std::vector<std::string_view>& items);

}  // namespace shadelab::json
