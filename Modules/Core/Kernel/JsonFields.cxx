#include "JsonFields.h"

#include "Lithology.h"

#include <cmath>
#include <sstream>

namespace geosketch
{
namespace
{
constexpr int MaximumDepth = 64;

const char* typeName(const nlohmann::json& value)
{
  switch (value.type())
  {
    case nlohmann::json::value_t::null: return "null";
    case nlohmann::json::value_t::object: return "an object";
    case nlohmann::json::value_t::array: return "an array";
    case nlohmann::json::value_t::string: return "a string";
    case nlohmann::json::value_t::boolean: return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float: return "a number";
    case nlohmann::json::value_t::binary: return "binary data";
    case nlohmann::json::value_t::discarded: return "nothing";
  }
  return "a value";
}

std::string formatNumber(double v)
{
  std::ostringstream out;
  out << v;
  return out.str();
}

struct DepthExceeded
{
};
}

nlohmann::json JsonFields::parse(const std::string& text) const
{
  try
  {
    nlohmann::json::parser_callback_t limitDepth =
      [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) -> bool
    {
      if (depth > MaximumDepth)
        throw DepthExceeded{};
      return true;
    };
    return nlohmann::json::parse(text, limitDepth, /*allow_exceptions=*/true,
      /*ignore_comments=*/false);
  }
  catch (const DepthExceeded&)
  {
    fail("", "not a usable JSON document: nested deeper than " + std::to_string(MaximumDepth) +
        " levels");
  }
  catch (const nlohmann::json::parse_error& e)
  {
    // Translate the byte offset into a line and column a person can find.
    std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < offset && i < text.size(); ++i)
    {
      if (text[i] == '\n')
      {
        ++line;
        column = 1;
      }
      else
        ++column;
    }
    std::string what = e.what();
    const auto colon = what.rfind(": ");
    std::string detail = colon == std::string::npos ? what : what.substr(colon + 2);
    fail("", "not JSON (line " + std::to_string(line) + ", column " + std::to_string(column) +
        "): " + detail);
  }
  catch (const nlohmann::json::out_of_range& e)
  {
    // A number literal beyond the range of a double ("1e999"): the lexer
    // reports it as out_of_range 406, not as a parse_error.
    std::string what = e.what();
    const auto bracket = what.find("] ");
    fail("", "not a usable JSON document: " +
        (bracket == std::string::npos ? what : what.substr(bracket + 2)));
  }
}

void JsonFields::fail(const std::string& pointer, const std::string& message) const
{
  throw DocumentError(File, pointer, message);
}

void JsonFields::warn(const std::string& pointer, const std::string& message) const
{
  if (Warnings)
    Warnings->push_back(File + ": " + (pointer.empty() ? std::string("(document)") : pointer) +
      ": " + message);
}

const nlohmann::json& JsonFields::object(
  const nlohmann::json& value, const std::string& pointer) const
{
  if (!value.is_object())
    fail(pointer, std::string("expected an object, found ") + typeName(value));
  return value;
}

const nlohmann::json& JsonFields::array(
  const nlohmann::json& value, const std::string& pointer) const
{
  if (!value.is_array())
    fail(pointer, std::string("expected an array, found ") + typeName(value));
  return value;
}

const nlohmann::json& JsonFields::required(
  const nlohmann::json& obj, const std::string& pointer, const char* key) const
{
  const auto it = obj.find(key);
  if (it == obj.end())
    fail(pointer, std::string("missing required key \"") + key + "\"");
  return *it;
}

const nlohmann::json* JsonFields::optional(const nlohmann::json& obj, const char* key) const
{
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

void JsonFields::warnUnknownKeys(const nlohmann::json& obj, const std::string& pointer,
  std::initializer_list<const char*> known) const
{
  for (auto it = obj.begin(); it != obj.end(); ++it)
  {
    bool isKnown = false;
    for (const char* k : known)
      isKnown = isKnown || it.key() == k;
    if (!isKnown)
      warn(appendPointer(pointer, it.key()), "unknown key ignored");
  }
}

double JsonFields::number(const nlohmann::json& value, const std::string& pointer) const
{
  if (!value.is_number())
    fail(pointer, std::string("expected a number, found ") + typeName(value));
  const double v = value.get<double>();
  if (!std::isfinite(v) || std::abs(v) > MaximumMagnitude)
    fail(pointer, "number out of range (magnitude above " + formatNumber(MaximumMagnitude) + ")");
  return v;
}

double JsonFields::numberIn(
  const nlohmann::json& value, const std::string& pointer, double lo, double hi) const
{
  const double v = number(value, pointer);
  if (v < lo || v > hi)
    fail(pointer,
      formatNumber(v) + " is out of range [" + formatNumber(lo) + ", " + formatNumber(hi) + "]");
  return v;
}

long long JsonFields::integer(const nlohmann::json& value, const std::string& pointer) const
{
  if (value.is_number_integer())
  {
    if (value.is_number_unsigned() && value.get<unsigned long long>() > 1000000000ULL)
      fail(pointer, "integer out of range");
    const long long v = value.get<long long>();
    if (v > 1000000000LL || v < -1000000000LL)
      fail(pointer, "integer out of range");
    return v;
  }
  if (value.is_number_float())
  {
    const double v = value.get<double>();
    if (std::isfinite(v) && std::floor(v) == v && std::abs(v) <= 1.0e9)
      return static_cast<long long>(v);
    fail(pointer, "expected an integer, found " + formatNumber(v));
  }
  fail(pointer, std::string("expected an integer, found ") + typeName(value));
}

std::string JsonFields::string(const nlohmann::json& value, const std::string& pointer) const
{
  if (!value.is_string())
    fail(pointer, std::string("expected a string, found ") + typeName(value));
  return value.get<std::string>();
}

std::string JsonFields::nonEmptyString(
  const nlohmann::json& value, const std::string& pointer) const
{
  std::string s = string(value, pointer);
  if (s.empty())
    fail(pointer, "expected a non-empty string");
  return s;
}

bool JsonFields::boolean(const nlohmann::json& value, const std::string& pointer) const
{
  if (!value.is_boolean())
    fail(pointer, std::string("expected true or false, found ") + typeName(value));
  return value.get<bool>();
}

std::string JsonFields::choice(const nlohmann::json& value, const std::string& pointer,
  std::initializer_list<const char*> choices) const
{
  std::string s = string(value, pointer);
  std::string list;
  for (const char* c : choices)
  {
    if (s == c)
      return s;
    if (!list.empty())
      list += ", ";
    list += std::string("\"") + c + "\"";
  }
  fail(pointer, "\"" + s + "\" is not one of " + list);
}

std::string JsonFields::lithology(const nlohmann::json& value, const std::string& pointer) const
{
  std::string name = string(value, pointer);
  if (!isLithologyName(name))
    fail(pointer, "unknown lithology \"" + name + "\"; known: " + lithologyNameList());
  return name;
}

std::string JsonFields::color(const nlohmann::json& value, const std::string& pointer) const
{
  std::string s = string(value, pointer);
  bool ok = s.size() == 7 && s[0] == '#';
  for (std::size_t i = 1; ok && i < s.size(); ++i)
    ok = std::isxdigit(static_cast<unsigned char>(s[i])) != 0;
  if (!ok)
    fail(pointer, "expected a colour \"#rrggbb\", found \"" + s + "\"");
  return s;
}

Point2 JsonFields::point(const nlohmann::json& value, const std::string& pointer) const
{
  array(value, pointer);
  if (value.size() != 2)
    fail(pointer, "expected a point [x, y], found an array of " + std::to_string(value.size()));
  return Point2(number(value[0], appendPointer(pointer, 0)), number(value[1], appendPointer(pointer, 1)));
}

Polyline2 JsonFields::polyline(
  const nlohmann::json& value, const std::string& pointer, std::size_t minimum) const
{
  array(value, pointer);
  if (value.size() < minimum)
    fail(pointer, "expected at least " + std::to_string(minimum) + " points, found " +
        std::to_string(value.size()));
  Polyline2 out;
  out.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i)
    out.push_back(point(value[i], appendPointer(pointer, i)));
  return out;
}
}
