// The -D (data), -T (temporary) and -S (shared) arguments of the test driver.
#pragma once

#include <string>

struct TestArguments
{
  std::string data, temporary, shared;
  TestArguments(int argc, char* argv[])
  {
    for (int i = 1; i + 1 < argc; ++i)
    {
      const std::string flag = argv[i];
      if (flag == "-D")
        data = argv[++i];
      else if (flag == "-T")
        temporary = argv[++i];
      else if (flag == "-S")
        shared = argv[++i];
    }
  }
};
