#include "RockColors.h"

#include <cctype>

namespace geosketch
{
std::optional<Rgb> parseHexColor(const std::string& text)
{
  if (text.size() != 7 || text[0] != '#')
    return std::nullopt;
  Rgb out{};
  for (int c = 0; c < 3; ++c)
  {
    int v = 0;
    for (int d = 0; d < 2; ++d)
    {
      const char ch = static_cast<char>(std::tolower(static_cast<unsigned char>(text[1 + 2 * c + d])));
      int digit;
      if (ch >= '0' && ch <= '9')
        digit = ch - '0';
      else if (ch >= 'a' && ch <= 'f')
        digit = ch - 'a' + 10;
      else
        return std::nullopt;
      v = v * 16 + digit;
    }
    out[static_cast<std::size_t>(c)] = v / 255.0;
  }
  return out;
}

Rgb rockColor(const MapDocument& document, const std::string& rock, int index)
{
  if (const RockLegend* legend = document.findRock(rock))
    if (legend->color)
      if (const auto c = parseHexColor(*legend->color))
        return *c;
  static const char* const Palette[10] = { "#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f", "#edc948",
    "#b07aa1", "#ff9da7", "#9c755f", "#bab0ac" };
  const int k = ((index % 10) + 10) % 10;
  return *parseHexColor(Palette[k]);
}
}
