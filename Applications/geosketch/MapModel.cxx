#include "MapModel.h"

#include "CommandLine.h"
#include "MapDocumentIO.h"
#include "Progress.h"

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
  {
    Progress progress("modelling " + path);
    m.interpretation = interpretMap(m.document);
    progress.update(0.2);
    m.model = GeologicModel::build(m.document, m.interpretation, &m.report);
    progress.update(1.0);
  }
  printWarnings(warnings);
  printWarnings(m.interpretation.warnings);
  printWarnings(m.report.warnings);
  printWarnings(m.report.errors);
  return m;
}

void classifyPoints(const GeologicModel& model, const std::vector<Point3>& points, std::vector<int>& rocks)
{
  rocks.assign(points.size(), GeologicModel::Undecided);
  // In 50 parallel pieces, so the progress bar moves.
  Progress progress("classifying " + std::to_string(points.size()) + " points");
  const std::size_t pieces = 50, n = points.size();
  for (std::size_t k = 0; k < pieces; ++k)
  {
    const vtkIdType from = static_cast<vtkIdType>(n * k / pieces), to = static_cast<vtkIdType>(n * (k + 1) / pieces);
    vtkSMPTools::For(from, to, 256,
      [&](vtkIdType begin, vtkIdType end)
      {
        model.classify(points.data() + begin, static_cast<std::size_t>(end - begin), rocks.data() + begin);
      });
    progress.update(double(k + 1) / pieces);
  }
}
}
