#include "CommandLine.h"

#include "DocumentError.h"

#include <exception>
#include <iostream>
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
}
