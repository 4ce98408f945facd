// What kind of GeoSketch document a file is, from its `format` field, without
// reading the document itself (a reader choosing between map and section
// sketches, which are both .json).
#pragma once

#include <string>

namespace geosketch
{
/// The file's `format` ("geosketch-map/1", "geosketch-section/1", ...), or
/// "" when it cannot be read, is not JSON, or has no string `format`.
std::string documentFormatOf(const std::string& path);

/// Whether a format names a map sketch (geosketch-map/N) or a section
/// sketch (geosketch-section/N), of any version.
bool isMapFormat(const std::string& format);
bool isSectionFormat(const std::string& format);
}
