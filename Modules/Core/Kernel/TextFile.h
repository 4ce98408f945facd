// Whole-file text input and atomic output.
#pragma once

#include <string>

namespace geosketch
{
/// Reads a whole file; throws DocumentError (pointer "") when it cannot.
std::string readTextFile(const std::string& path);
/// Writes `text` to `path` through a temporary file in the same folder and a
/// rename, so readers never see a partial file. Throws std::runtime_error.
void writeTextFileAtomically(const std::string& path, const std::string& text);
}
