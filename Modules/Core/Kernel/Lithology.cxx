#include "Lithology.h"

#include <algorithm>

namespace geosketch
{
const std::vector<std::string>& lithologyNames()
{
  static const std::vector<std::string> names = { "sandstone", "siltstone", "shale", "mudstone",
    "limestone", "dolomite", "chalk", "conglomerate", "breccia", "salt", "coal", "granite", "basalt",
    "gneiss" };
  return names;
}

bool isLithologyName(const std::string& name)
{
  const auto& names = lithologyNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string lithologyNameList()
{
  std::string out;
  for (const auto& name : lithologyNames())
  {
    if (!out.empty())
      out += ", ";
    out += name;
  }
  return out;
}
}
