// Reading and writing `geosketch-map/1` documents, exactly as
// ../shared/spec/map-sketch.md specifies. Every violation is a DocumentError
// naming the file and the JSON pointer; unknown keys become warnings.
#pragma once

#include "MapDocument.h"

#include <string>
#include <vector>

namespace geosketch
{
/// Parses a document from text. `name` is used in messages (a file name).
MapDocument parseMapDocument(
  const std::string& text, const std::string& name, std::vector<std::string>* warnings = nullptr);
/// Reads and parses a file.
MapDocument readMapDocument(const std::string& path, std::vector<std::string>* warnings = nullptr);
/// The document as JSON text (pretty printed).
std::string formatMapDocument(const MapDocument& document);
/// Writes the document atomically (temporary file, then rename).
void writeMapDocument(const MapDocument& document, const std::string& path);
}
