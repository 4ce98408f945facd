#include "SketchFiles.h"

#include "Autosave.h"
#include "SectionWindow.h"
#include "StudioWindow.h"

#include "MapDocumentIO.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace geosketch::studio
{
SketchKind sketchKindOf(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
  if (j.is_object() && j.contains("format") && j["format"].is_string() &&
    j["format"].get<std::string>().rfind("geosketch-section/", 0) == 0)
    return SketchKind::Section;
  return SketchKind::Map;
}

MapDocument newMapDocument()
{
  MapDocument d;
  d.map.bounds = Box2{ 0, 0, 1000, 1000 };
  d.map.top = 0;
  d.map.bottom = -400;
  return d;
}

SectionDocument newSectionDocument()
{
  SectionDocument d;
  d.section = SectionFrame{ 1000, 400, 600 };
  return d;
}

QMainWindow* openSketchWindow(SketchKind kind, const std::string& path)
{
  QMainWindow* window = nullptr;
  if (kind == SketchKind::Section)
  {
    SectionDocument document = path.empty() ? newSectionDocument() : readSectionDocument(path);
    if (std::optional<SectionDocument> saved = recoverAutosave(path, document))
      document = std::move(*saved);
    auto* w = new SectionWindow(document, path);
    w->setAutosave(path);
    window = w;
  }
  else
  {
    MapDocument document = path.empty() ? newMapDocument() : readMapDocument(path);
    if (std::optional<MapDocument> saved = recoverAutosave(path, document))
      document = std::move(*saved);
    auto* w = new StudioWindow(document, path);
    w->setAutosave(path);
    window = w;
  }
  window->setAttribute(Qt::WA_DeleteOnClose);
  window->show();
  return window;
}
}
