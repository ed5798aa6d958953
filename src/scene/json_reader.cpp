// src/scene/json_reader.cpp — the JSON path tracking and the "expected ..." errors of scene files.
#include "json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>
#include <vector>

#include <fmt/format.h>

namespace shadelab::json {
namespace {

bool is_identifier(std::string_view key) {
  if (key.empty()) return false;
  return std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

// nlohmann's what() is "[json.exception.parse_error.101] parse error at line 1, column 2: <detail>";
// we give our own position, so keep only the detail.
std::string exception_detail(const std::string& what) {
  const std::size_t bracket = what.find("] ");
  std::size_t start = bracket == std::string::npos ? 0 : bracket + 2;
  const std::size_t colon = what.find(": ", start);
  if (what.compare(start, 11, "parse error") == 0 && colon != std::string::npos) start = colon + 2;
  return what.substr(start);
}

// Duplicate keys: nlohmann keeps the last of them silently, so a scene file's earlier value would vanish.
// The parse callback sees every key; a stack of the objects and arrays open at the moment gives the JSON
// path of the one that repeats ("materials.red.diffuse", "lights[2].position").
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(const std::string& file) : file_(file) {}

  bool operator()(int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        enter_value();
        frames_.push_back(Frame{event == Event::array_start, -1, {}, {}});
        break;
      case Event::object_end:
      case Event::array_end:
        if (!frames_.empty()) frames_.pop_back();
        break;
      case Event::key: {
        Frame& f = frames_.back();
        std::string key = parsed.get<std::string>();
        if (!f.keys.insert(key).second) {
          f.key = key;
          throw InputError(file_, path(), "the key appears twice in this object (expected each key once)");
        }
        f.key = std::move(key);
        break;
      }
      case Event::value: enter_value(); break;
    }
    return true;
  }

 private:
  struct Frame {
    bool array = false;
    long index = -1;
    std::set<std::string> keys;
    std::string key;
  };
  void enter_value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) {
      if (f.array) {
        p += "[" + std::to_string(f.index) + "]";
      } else {
        if (!p.empty()) p += '.';
        p += f.key;
      }
    }
    return p;
  }
  const std::string& file_;
  std::vector<Frame> frames_;
};

}  // namespace

std::string line_and_column(const std::string& text, std::size_t byte) {
  byte = std::min(byte, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < byte; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return fmt::format("line {}, column {}", line, column);
}

nlohmann::json parse_document(const std::string& text, const std::string& file) {
  try {
    DuplicateKeyCheck duplicates(file);
    return nlohmann::json::parse(text, std::ref(duplicates));
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte counts the bytes read, so the offending character is the one before it.
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    throw InputError(file, line_and_column(text, offset), "invalid JSON: " + exception_detail(e.what()));
  } catch (const nlohmann::json::exception& e) {
    // A number too large for a double ("1e999") arrives as out_of_range without a position: find the
    // literal in the text instead.
    std::string detail = exception_detail(e.what());
    std::string where;
    const std::size_t open = detail.find('\'');
    const std::size_t close = open == std::string::npos ? open : detail.find('\'', open + 1);
    if (close != std::string::npos) {
      const std::size_t at = text.find(detail.substr(open + 1, close - open - 1));
      if (at != std::string::npos) where = line_and_column(text, at);
    }
    throw InputError(file, where, "invalid JSON: " + detail + " (expected a finite number)");
  }
}

std::string join(const std::vector<std::string_view>& items) {
  std::string s;
  for (std::string_view item : items) {
    if (!s.empty()) s += ", ";
    s += item;
  }
  return s;
}

std::string join(std::initializer_list<std::string_view> items) { return join(std::vector<std::string_view>(items)); }

void JsonNode::fail(const std::string& what) const { throw InputError(*file_, path_, what); }

std::string JsonNode::type_name() const {
  switch (value_->type()) {
    case nlohmann::json::value_t::null: return "null";
    case nlohmann::json::value_t::object: return "an object";
    case nlohmann::json::value_t::array: return "an array";
    case nlohmann::json::value_t::string: return "a string";
    case nlohmann::json::value_t::boolean: return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

std::string JsonNode::child_path(std::string_view key) const {
  if (!is_identifier(key)) return fmt::format("{}[\"{}\"]", path_, key);
  return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
}

const JsonNode& JsonNode::expect_object(const std::vector<std::string_view>& allowed, std::string_view what) const {
  if (!value_->is_object()) fail(fmt::format("expected {} (a JSON object), got {}", what, type_name()));
  for (const auto& [key, value] : value_->items()) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      throw InputError(*file_, child_path(key),
                       fmt::format("unknown key \"{}\" in {} (expected one of {})", key, what, join(allowed)));
  }
  return *this;
}

const JsonNode& JsonNode::expect_object(std::initializer_list<std::string_view> allowed, std::string_view what) const {
  return expect_object(std::vector<std::string_view>(allowed), what);
}

bool JsonNode::has(std::string_view key) const { return value_->is_object() && value_->contains(key); }

JsonNode JsonNode::at(std::string_view key) const {
  if (!has(key)) fail(fmt::format("missing key \"{}\"", key));
  return JsonNode(value_->find(key).value(), child_path(key), *file_);
}

std::optional<JsonNode> JsonNode::find(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return at(key);
}

std::vector<std::pair<std::string, JsonNode>> JsonNode::members() const {
  if (!value_->is_object()) fail("expected an object, got " + type_name());
  std::vector<std::pair<std::string, JsonNode>> result;
  for (const auto& [key, value] : value_->items()) result.emplace_back(key, JsonNode(value, child_path(key), *file_));
  return result;
}

std::vector<JsonNode> JsonNode::elements() const {
  if (!value_->is_array()) fail("expected an array, got " + type_name());
  std::vector<JsonNode> result;
  result.reserve(value_->size());
  for (std::size_t i = 0; i < value_->size(); ++i)
    result.emplace_back((*value_)[i], fmt::format("{}[{}]", path_, i), *file_);
  return result;
}

float JsonNode::number() const {
  if (!value_->is_number()) fail("expected a number, got " + type_name());
  const double d = value_->get<double>();
  // A double may be finite where its float is not (1e39): the renderer works in float.
  if (!std::isfinite(d) || std::abs(d) > static_cast<double>(std::numeric_limits<float>::max()))
    fail(fmt::format("expected a finite number, got {}", d));
  return static_cast<float>(d);
}

float JsonNode::number_in(float lo, float hi) const {
  const float x = number();
  if (x < lo || x > hi) fail(fmt::format("expected a number in [{}, {}], got {}", lo, hi, x));
  return x;
}

float JsonNode::positive() const {
  const float x = number();
  if (!(x > 0.0f)) fail(fmt::format("expected a number > 0, got {}", x));
  return x;
}

float JsonNode::non_negative() const {
  const float x = number();
  if (!(x >= 0.0f)) fail(fmt::format("expected a number >= 0, got {}", x));
  return x;
}

std::int64_t JsonNode::integer_in(std::int64_t lo, std::int64_t hi) const {
  if (!value_->is_number()) fail("expected an integer, got " + type_name());
  const double d = value_->get<double>();
  if (!std::isfinite(d) || d != std::floor(d)) fail(fmt::format("expected an integer, got {}", d));
  if (d < static_cast<double>(lo) || d > static_cast<double>(hi))
    fail(fmt::format("expected an integer in [{}, {}], got {}", lo, hi, d));
  return static_cast<std::int64_t>(d);
}

bool JsonNode::boolean() const {
  if (!value_->is_boolean()) fail("expected true or false, got " + type_name());
  return value_->get<bool>();
}

std::string JsonNode::string() const {
  if (!value_->is_string()) fail("expected a string, got " + type_name());
  return value_->get<std::string>();
}

std::string JsonNode::one_of(std::initializer_list<std::string_view> choices) const {
  if (!value_->is_string()) fail(fmt::format("expected one of {}, got {}", join(choices), type_name()));
  std::string s = value_->get<std::string>();
  if (std::find(choices.begin(), choices.end(), s) == choices.end())
    fail(fmt::format("expected one of {}, got \"{}\"", join(choices), s));
  return s;
}

std::vector<float> JsonNode::numbers(std::size_t n) const {
  if (!value_->is_array() || value_->size() != n) {
    const std::string got = value_->is_array() ? fmt::format("{} elements", value_->size()) : type_name();
    fail(fmt::format("expected an array of {} numbers, got {}", n, got));
  }
  std::vector<float> result;
  for (const JsonNode& e : elements()) result.push_back(e.number());
  return result;
}

Vec2 JsonNode::vec2() const {
  const std::vector<float> v = numbers(2);
  return {v[0], v[1]};
}

Vec3 JsonNode::vec3() const {
  const std::vector<float> v = numbers(3);
  return {v[0], v[1], v[2]};
}

Vec4 JsonNode::vec4() const {
  const std::vector<float> v = numbers(4);
  return {v[0], v[1], v[2], v[3]};
}

Vec3 JsonNode::color() const {
  const Vec3 c = vec3();
  if (c.x < 0.0f || c.y < 0.0f || c.z < 0.0f) fail("expected a colour with components >= 0");
  return c;
}

Vec3 JsonNode::direction() const {
  const Vec3 d = vec3();
  if (glm::dot(DVec3(d), DVec3(d)) == 0.0) fail("expected a non-zero direction");
  return d;
}

}  // namespace shadelab::json
