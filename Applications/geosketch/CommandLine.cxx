#include "CommandLine.h"

#include "DocumentError.h"

#include <cmath>
#include <regex>
#include <exception>
#include <iostream>
#include <sstream>
#include <vector>

namespace geosketch::cli
{
int runGuarded(const std::function<int()>& body)
{
  try
  {
    return body();
  }
  catch (const DocumentError& e)
  {
    std::cerr << "error: " << e.what() << "\n";
    return BadInput;
  }
  catch (const std::exception& e)
  {
    std::cerr << "error: " << e.what() << "\n";
    return NothingBuilt;
  }
}

void printWarnings(const std::vector<std::string>& warnings)
{
  for (const auto& w : warnings)
    std::cerr << "warning: " << w << "\n";
}

std::vector<std::vector<double>> readNumberRows(
  std::istream& in, const std::string& name, int count, const std::string& shape)
{
  std::vector<std::vector<double>> rows;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line))
  {
    ++number;
    const std::string text = line;
    const auto hash = line.find('#');
    if (hash != std::string::npos)
      line.erase(hash);
    std::istringstream fields(line);
    std::vector<double> row(static_cast<std::size_t>(count));
    std::string first;
    if (!(fields >> first))
      continue; // blank line
    fields.clear();
    fields.str(line);
    bool ok = true;
    for (double& v : row)
      ok = ok && (fields >> v) && std::isfinite(v);
    std::string extra;
    if (!ok || (fields >> extra))
      throw DocumentError(name, "",
        "line " + std::to_string(number) + ": expected " + shape + " (" + std::to_string(count) +
          " numbers), found \"" + text + "\"");
    rows.push_back(std::move(row));
  }
  if (in.bad())
    throw DocumentError(name, "", "cannot be read");
  return rows;
}

std::array<int, 2> parseWindowSize(const std::string& text)
{
  static const std::regex form("^([0-9]+)x([0-9]+)$");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    throw DocumentError("--size", "", "expected WxH (for example 1200x900), found \"" + text + "\"");
  const long w = std::stol(m[1].str()), h = std::stol(m[2].str());
  if (w < 16 || h < 16 || w > 8192 || h > 8192)
    throw DocumentError("--size", "", "width and height must lie in [16, 8192], found \"" + text + "\"");
  return { static_cast<int>(w), static_cast<int>(h) };
}
}
