#include "MapModeller.h"

namespace geosketch
{
bool MapModel::anythingBuilt() const
{
  if (report)
    for (const auto& s : report->series)
      if (s.built)
        return true;
  return false;
}

MapModeller::MapModeller(bool keep, const GeologicModelOptions& options)
  : Interpreter(keep)
  , Modeller(options)
  , Keep(keep)
{
}

void MapModeller::clear()
{
  Interpreter.clear();
  Modeller.clear();
}

MapModel MapModeller::model(MapDocument document)
{
  auto doc = std::make_shared<const MapDocument>(std::move(document));
  auto interpretation = std::make_shared<const MapInterpretation>(Interpreter.interpret(*doc));
  return model(std::move(doc), std::move(interpretation));
}

MapModel MapModeller::model(std::shared_ptr<const MapDocument> document, std::shared_ptr<const MapInterpretation> interpretation)
{
  MapModel out;
  auto report = std::make_shared<GeologicModelReport>();
  out.model = std::make_shared<const GeologicModel>(Modeller.build(*document, *interpretation, report.get()));
  if (!Keep)
    Modeller.clear();
  out.report = std::move(report);
  out.document = std::move(document);
  out.interpretation = std::move(interpretation);
  return out;
}

MapModel modelMap(MapDocument document, const GeologicModelOptions& options)
{
  return MapModeller(false, options).model(std::move(document));
}
}
