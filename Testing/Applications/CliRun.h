// Running `geosketch` as a user does, for the command-line tests: exit code,
// stdout and stderr, and temporary input files.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace geosketch::clitest
{
/// A path in the test's temporary folder private to this process (ctest runs
/// the tests of this executable in parallel processes).
inline std::string tempPath(const std::string& name)
{
  return testing::TempDir() + "/geosketch-" + std::to_string(getpid()) + "-" + name;
}

struct Outcome
{
  int code = -1;
  std::string out, err;
};

/// Runs `EXECUTABLE ARGUMENTS` through the shell (so "< file" works),
/// after `prefix` (e.g. "env -u DISPLAY ").
inline Outcome runProgram(const std::string& executable, const std::string& arguments, const std::string& prefix = "")
{
  const std::string errFile = tempPath("stderr.txt");
  const std::string command = prefix + executable + " " + arguments + " 2>" + errFile;
  Outcome r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe)
    return r;
  std::array<char, 4096> buffer{};
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    r.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(errFile);
  r.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return r;
}

/// Runs `geosketch ARGUMENTS` so.
inline Outcome run(const std::string& arguments, const std::string& prefix = "")
{
  return runProgram(GEOSKETCH_EXECUTABLE, arguments, prefix);
}

inline std::string writeTemp(const std::string& name, const std::string& text)
{
  const std::string path = tempPath(name);
  std::ofstream(path) << text;
  return path;
}

inline bool exists(const std::string& path)
{
  return bool(std::ifstream(path));
}
}
