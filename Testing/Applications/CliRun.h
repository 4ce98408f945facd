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

namespace geosketch::clitest
{
struct Outcome
{
  int code = -1;
  std::string out, err;
};

/// Runs `geosketch ARGUMENTS` through the shell (so "< file" works).
inline Outcome run(const std::string& arguments)
{
  const std::string errFile = testing::TempDir() + "/geosketch-stderr.txt";
  const std::string command = std::string(GEOSKETCH_EXECUTABLE) + " " + arguments + " 2>" + errFile;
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

inline std::string writeTemp(const std::string& name, const std::string& text)
{
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

inline bool exists(const std::string& path)
{
  return bool(std::ifstream(path));
}
}
