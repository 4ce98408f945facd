#include "SymbolGroups.h"

namespace geosketch
{
std::vector<SymbolGroup> groupSymbolStrokes(const std::vector<Stroke>& strokes)
{
  std::vector<SymbolGroup> groups;
  bool open = false;      // the last group may still take symbol/base strokes
  bool takesAngle = false; // the last group may still take angle strokes
  for (std::size_t i = 0; i < strokes.size(); ++i)
  {
    const Stroke& s = strokes[i];
    const int index = static_cast<int>(i);
    if (s.pen == Pen::Symbol || s.pen == Pen::Base)
    {
      bool startNew = !open;
      if (open && !groups.back().strokes.empty())
      {
        const Stroke& prev = strokes[groups.back().strokes.back()];
        if (prev.group != s.group)
          startNew = true;
        if (prev.pen == Pen::Symbol && !prev.time.empty() && !s.time.empty() &&
          s.time.front() - prev.time.back() > 1.0)
          startNew = true;
      }
      if (startNew)
        groups.push_back(SymbolGroup{});
      groups.back().strokes.push_back(index);
      open = true;
      takesAngle = true;
    }
    else if (s.pen == Pen::Angle)
    {
      if (takesAngle && !groups.empty())
        groups.back().angleStrokes.push_back(index);
      open = false;
    }
    else
    {
      open = false;
      takesAngle = false;
    }
  }
  return groups;
}
}
