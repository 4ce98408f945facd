// Names for rocks a contact stroke does not name ("a new rock name is made").
#pragma once

#include <set>
#include <string>

namespace geosketch
{
class RockNamer
{
public:
  /// Names already in use (legend, base rock, named strokes) are never made.
  void reserve(const std::string& name) { Used.insert(name); }
  /// The next unused name of the sequence A, B, ..., Z, AA, AB, ...
  std::string next();

private:
  std::set<std::string> Used;
  long long Counter = 0;
};
}
