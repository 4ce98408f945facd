#include "MapModel.h"

#include "CommandLine.h"
#include "MapDocumentIO.h"

#include <vtkSMPTools.h>

namespace geosketch::cli
{
bool MapModel::anythingBuilt() const
{
  for (const auto& s : report.series)
    if (s.built)
      return true;
  return false;
}

MapModel loadMapModel(const std::string& path)
{
  MapModel m;
  std::vector<std::string> warnings;
  m.document = readMapDocument(path, &warnings);
  m.interpretation = interpretMap(m.document);
  m.model = GeologicModel::build(m.document, m.interpretation, &m.report);
  printWarnings(warnings);
  printWarnings(m.interpretation.warnings);
  printWarnings(m.report.warnings);
  printWarnings(m.report.errors);
  return m;
}

void classifyPoints(const GeologicModel& model, const std::vector<Point3>& points, std::vector<int>& rocks)
{
  rocks.assign(points.size(), GeologicModel::Undecided);
  vtkSMPTools::For(0, static_cast<vtkIdType>(points.size()), 256,
    [&](vtkIdType begin, vtkIdType end)
    {
      model.classify(points.data() + begin, static_cast<std::size_t>(end - begin), rocks.data() + begin);
    });
}
}
