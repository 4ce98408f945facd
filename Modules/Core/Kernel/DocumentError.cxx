#include "DocumentError.h"

#include <cmath>

namespace geosketch
{
namespace
{
std::string describe(const std::string& file, const std::string& pointer, const std::string& message)
{
  std::string where = file.empty() ? std::string("<document>") : file;
  // (A command-line option at fault is named alone: it has no document.)
  if (pointer.empty() && where.rfind("--", 0) == 0)
    return where + ": " + message;
  where += ": ";
  where += pointer.empty() ? std::string("(document)") : pointer;
  return where + ": " + message;
}
}

DocumentError::DocumentError(std::string file, std::string pointer, std::string message)
  : std::runtime_error(describe(file, pointer, message))
  , File(std::move(file))
  , Pointer(std::move(pointer))
  , Message(std::move(message))
{
}

std::string appendPointer(const std::string& pointer, const std::string& token)
{
  std::string out = pointer;
  out += '/';
  for (char c : token)
  {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string appendPointer(const std::string& pointer, std::size_t index)
{
  return pointer + "/" + std::to_string(index);
}

}
