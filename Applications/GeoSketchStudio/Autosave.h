// Autosave: after every change the sketch is written (a temporary file
// renamed) to a file of its own in the user's data folder
// (QStandardPaths::AppDataLocation/autosave, `$XDG_DATA_HOME/GeoSketch
// Studio/autosave` on Linux), one per document (named by a hash of the
// document's absolute path; `untitled` for a new map, `untitled-section`
// for a new section). Opening that document again when its autosave
// differs from it reopens the autosave, so that a crash loses nothing;
// saving the document removes it.
#pragma once

#include "MapDocument.h"
#include "SectionDocument.h"

#include <optional>
#include <string>

namespace geosketch::studio
{
/// The autosave file of the document at `documentPath` (empty: a new map,
/// or with `section` a new section).
std::string autosavePath(const std::string& documentPath, bool section = false);
/// Writes `document` there (throws std::runtime_error when it cannot).
void autosave(const MapDocument& document, const std::string& documentPath);
void autosave(const SectionDocument& document, const std::string& documentPath);
/// The autosaved sketch of the document, when there is one that reads and
/// differs from `onDisk` (the document as it was saved).
std::optional<MapDocument> recoverAutosave(const std::string& documentPath, const MapDocument& onDisk);
std::optional<SectionDocument> recoverAutosave(const std::string& documentPath, const SectionDocument& onDisk);
/// Removes the autosave (after a save).
void discardAutosave(const std::string& documentPath, bool section = false);
}
