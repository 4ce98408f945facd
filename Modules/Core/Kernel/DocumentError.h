// The error every document reader throws: the file, the place (a JSON pointer)
// and what is wrong there, printed "FILE: POINTER: MESSAGE" ("(document)" for
// the whole text). The command line throws it for its options too, with the
// option as the file and no pointer: "--OPTION: MESSAGE".
#pragma once

#include <stdexcept>
#include <string>

namespace geosketch
{
class DocumentError : public std::runtime_error
{
public:
  /// `pointer` is an RFC 6901 JSON pointer ("" for the whole document).
  DocumentError(std::string file, std::string pointer, std::string message);

  const std::string& file() const { return File; }
  const std::string& pointer() const { return Pointer; }
  const std::string& message() const { return Message; }

private:
  std::string File;
  std::string Pointer;
  std::string Message;
};

/// Appends one reference token to a JSON pointer, escaping '~' and '/'.
std::string appendPointer(const std::string& pointer, const std::string& token);
std::string appendPointer(const std::string& pointer, std::size_t index);
}
