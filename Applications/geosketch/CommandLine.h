// What every sub-command shares: exit codes (cli.md) and how failures are told.
#pragma once

#include <array>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace CLI
{
class App;
}

namespace geosketch::cli
{
enum ExitCode
{
  Done = 0,
  NothingBuilt = 1,
  BadInput = 2
};

/// Runs a command body and turns exceptions into the exit codes of cli.md:
/// DocumentError -> 2 (with the file and JSON pointer), anything else -> 1.
int runGuarded(const std::function<int()>& body);

/// Prints warnings to stderr, one per line, prefixed with "warning: ".
void printWarnings(const std::vector<std::string>& warnings);

/// Rows of `count` finite numbers, one per line ('#' starts a comment, blank
/// lines skipped); a line that is not such a row is a DocumentError naming
/// `name` and the line (`shape` says what was expected, e.g. "\"x y\"").
std::vector<std::vector<double>> readNumberRows(
  std::istream& in, const std::string& name, int count, const std::string& shape);

/// `--size WxH` of a picture: 16 to 8192 pixels a side (DocumentError at
/// "--size" otherwise).
std::array<int, 2> parseWindowSize(const std::string& text);

/// Each sub-command registers itself; `run` is set to its body.
void addInterpretCommand(CLI::App& app, std::function<int()>& run);
void addQueryCommand(CLI::App& app, std::function<int()>& run);
void addImportCommand(CLI::App& app, std::function<int()>& run);
void addBuildCommand(CLI::App& app, std::function<int()>& run);
void addRenderCommand(CLI::App& app, std::function<int()>& run);
void addViewCommand(CLI::App& app, std::function<int()>& run);
void addSectionCommand(CLI::App& app, std::function<int()>& run);
void addReplayCommand(CLI::App& app, std::function<int()>& run);
void addReadAngleCommand(CLI::App& app, std::function<int()>& run);
}
