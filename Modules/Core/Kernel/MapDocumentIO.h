// Reading and writing `geosketch-map/1` documents, exactly as
// ../shared/spec/map-sketch.md specifies. Every violation is a DocumentError
// naming the file and the JSON pointer; unknown keys become warnings.
#pragma once

#include "MapDocument.h"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace geosketch
{
/// Parses a document from text. `name` is used in messages (a file name).
MapDocument parseMapDocument(
  const std::string& text, const std::string& name, std::vector<std::string>* warnings = nullptr);
/// Reads and parses a file.
MapDocument readMapDocument(const std::string& path, std::vector<std::string>* warnings = nullptr);
/// Parses a document given as JSON (what parseMapDocument does after
/// parsing the text).
MapDocument parseMapDocumentJson(
  const nlohmann::json& root, const std::string& name, std::vector<std::string>* warnings = nullptr);

/// The document as JSON, and as JSON text (pretty printed).
nlohmann::json mapDocumentJson(const MapDocument& document);
std::string formatMapDocument(const MapDocument& document);
/// One structure, and one series of the column, as the document writes them.
nlohmann::json structureJson(const Structure& structure);
nlohmann::json columnSeriesJson(const ColumnSeries& series);
/// Writes the document atomically (temporary file, then rename).
void writeMapDocument(const MapDocument& document, const std::string& path);
}
