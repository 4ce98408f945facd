#include "RockNames.h"

namespace geosketch
{
namespace
{
std::string letters(long long n)
{
  std::string s;
  ++n;
  while (n > 0)
  {
    --n;
    s.insert(s.begin(), static_cast<char>('A' + n % 26));
    n /= 26;
  }
  return s;
}
}

std::string RockNamer::next()
{
  for (;;)
  {
    std::string name = letters(Counter++);
    if (Used.insert(name).second)
      return name;
  }
}
}
