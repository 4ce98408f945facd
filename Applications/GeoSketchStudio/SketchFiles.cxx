#include "SketchFiles.h"

#include "Autosave.h"
#include "SectionWindow.h"
#include "StudioWindow.h"

#include "DocumentFormat.h"
#include "MapDocumentIO.h"

namespace geosketch::studio
{
SketchKind sketchKindOf(const std::string& path)
{
  return isSectionFormat(documentFormatOf(path)) ? SketchKind::Section : SketchKind::Map;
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
