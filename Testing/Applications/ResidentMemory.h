// The memory the test process holds (its resident set, /proc/self/status
// VmRSS), for the Studio's checks that the memory follows the history, not
// the number of changes made.
#pragma once

#include <fstream>
#include <string>

namespace geosketch::studiotest
{
/// Resident memory in KiB (0 where /proc does not say).
inline long residentKb()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0)
      return std::stol(line.substr(6));
  return 0L;
}
}
