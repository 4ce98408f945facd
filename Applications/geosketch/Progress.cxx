#include "Progress.h"

#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace geosketch::cli
{
Progress::Progress(std::string label)
  : Label(std::move(label))
  , Active(isatty(STDERR_FILENO) == 1)
{
  update(0.0);
}

Progress::~Progress()
{
  finish();
}

void Progress::update(double fraction)
{
  if (!Active)
    return;
  const int width = 30;
  const int filled = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * width + 0.5);
  const int percent = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100 + 0.5);
  if (percent == Shown)
    return;
  Shown = percent;
  std::fprintf(stderr, "\r%s [%s%s] %3d%%", Label.c_str(), std::string(filled, '#').c_str(),
    std::string(width - filled, ' ').c_str(), percent);
  std::fflush(stderr);
}

void Progress::finish()
{
  if (!Active)
    return;
  std::fprintf(stderr, "\r%*s\r", static_cast<int>(Label.size()) + 40, "");
  std::fflush(stderr);
  Active = false;
}
}
