#include "DocumentFormat.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace geosketch
{
std::string documentFormatOf(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return {};
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
  if (!j.is_object())
    return {};
  const auto f = j.find("format");
  return f != j.end() && f->is_string() ? f->get<std::string>() : std::string();
}

bool isMapFormat(const std::string& format)
{
  return format.rfind("geosketch-map/", 0) == 0;
}

bool isSectionFormat(const std::string& format)
{
  return format.rfind("geosketch-section/", 0) == 0;
}
}
