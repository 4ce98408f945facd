#include "TextFile.h"

#include "DocumentError.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace geosketch
{
std::string readTextFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw DocumentError(path, "", std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad())
    throw DocumentError(path, "", "cannot read");
  return buffer.str();
}

void writeTextFileAtomically(const std::string& path, const std::string& text)
{
  std::random_device device;
  const std::string temporary = path + ".tmp" + std::to_string(device() % 1000000);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
      throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
    out << text;
    out.flush();
    if (!out)
    {
      std::remove(temporary.c_str());
      throw std::runtime_error(path + ": cannot write");
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": cannot rename the written file into place: " + reason);
  }
}
}
