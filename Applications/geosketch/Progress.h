// A progress bar on stderr for long work (cli.md): drawn only when stderr is
// a terminal, silent otherwise.
#pragma once

#include <string>

namespace geosketch::cli
{
class Progress
{
public:
  explicit Progress(std::string label);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Shows `fraction` (0..1) done; redraws only when the bar changes.
  void update(double fraction);
  /// Clears the bar.
  void finish();

private:
  std::string Label;
  bool Active = false;
  int Shown = -1;
};
}
