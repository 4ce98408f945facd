#include "CommandLine.h"

#include "DocumentError.h"

#include <cmath>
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
}
