// Typed, validated access to the members of a parsed JSON document. Every
// failure is a DocumentError naming the file and the JSON pointer of the value.
#pragma once

#include "DocumentError.h"
#include "Geometry2.h"

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace geosketch
{
/// The largest magnitude accepted for a coordinate or length (map units).
/// Larger values are rejected as "huge numbers" rather than silently lose precision.
constexpr double MaximumMagnitude = 1.0e9;

class JsonFields
{
public:
  JsonFields(std::string file, std::vector<std::string>* warnings)
    : File(std::move(file))
    , Warnings(warnings)
  {
  }

  /// Parses text as JSON (depth limited), or throws a DocumentError with the
  /// line and column of the syntax error.
  nlohmann::json parse(const std::string& text) const;

  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const;
  void warn(const std::string& pointer, const std::string& message) const;

  const nlohmann::json& object(const nlohmann::json& value, const std::string& pointer) const;
  const nlohmann::json& array(const nlohmann::json& value, const std::string& pointer) const;

  /// The member `key` of an object; fails when missing.
  const nlohmann::json& required(
    const nlohmann::json& object, const std::string& pointer, const char* key) const;
  /// The member `key` of an object or nullptr when missing.
  const nlohmann::json* optional(const nlohmann::json& object, const char* key) const;
  /// Warns about members other than `known`.
  void warnUnknownKeys(const nlohmann::json& object, const std::string& pointer,
    std::initializer_list<const char*> known) const;

  double number(const nlohmann::json& value, const std::string& pointer) const;
  double numberIn(
    const nlohmann::json& value, const std::string& pointer, double lo, double hi) const;
  long long integer(const nlohmann::json& value, const std::string& pointer) const;
  std::string string(const nlohmann::json& value, const std::string& pointer) const;
  std::string nonEmptyString(const nlohmann::json& value, const std::string& pointer) const;
  bool boolean(const nlohmann::json& value, const std::string& pointer) const;
  /// One of `choices`; the message lists them.
  std::string choice(const nlohmann::json& value, const std::string& pointer,
    std::initializer_list<const char*> choices) const;
  /// A lithology name of lithology.md; the message lists the known names.
  std::string lithology(const nlohmann::json& value, const std::string& pointer) const;
  /// "#rrggbb"
  std::string color(const nlohmann::json& value, const std::string& pointer) const;
  Point2 point(const nlohmann::json& value, const std::string& pointer) const;
  /// At least `minimum` points.
  Polyline2 polyline(
    const nlohmann::json& value, const std::string& pointer, std::size_t minimum) const;

  const std::string& file() const { return File; }

private:
  std::string File;
  std::vector<std::string>* Warnings;
};
}
