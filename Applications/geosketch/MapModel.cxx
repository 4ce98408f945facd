#include "MapModel.h"

#include "CommandLine.h"
#include "MapDocumentIO.h"
#include "Progress.h"

#include "DocumentError.h"

#include "vtkCallbackCommand.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkSeriesCSG.h"
#include "vtkXMLMultiBlockDataReader.h"

#include <vtkSMPTools.h>

#include <filesystem>
#include <iostream>
#include <regex>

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

std::array<int, 3> parseResolution(const std::string& text)
{
  static const std::regex form("^([0-9]+)x([0-9]+)x([0-9]+)$");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    throw DocumentError("--resolution", "", "expected NXxNYxNZ (for example 100x100x36), found \"" + text + "\"");
  std::array<int, 3> r{};
  for (int a = 0; a < 3; ++a)
  {
    const long v = std::stol(m[static_cast<std::size_t>(a + 1)].str());
    if (v < 2 || v > 2000)
      throw DocumentError("--resolution", "", "each of NX, NY and NZ must lie in [2, 2000], found \"" + text + "\"");
    r[static_cast<std::size_t>(a)] = static_cast<int>(v);
  }
  return r;
}

vtkSmartPointer<vtkMultiBlockDataSet> meshRockSolids(const MapModel& m, const std::array<int, 3>& resolution,
  const std::string& label, vtkImplicitFunction* cut, bool volume)
{
  std::vector<int> ids;
  for (const auto& s : m.interpretation.series)
    ids.push_back(s.id);
  vtkNew<vtkSeriesCSG> csg;
  csg->SetModel(std::make_shared<GeologicModel>(m.model), ids);
  csg->SetResolution(resolution[0], resolution[1], resolution[2]);
  csg->SetCutFunction(cut);
  csg->SetVolume(volume);
  Progress progress("meshing " + label);
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(&progress);
  onProgress->SetCallback([](vtkObject* caller, unsigned long, void* client, void*)
    { static_cast<Progress*>(client)->update(static_cast<vtkAlgorithm*>(caller)->GetProgress()); });
  csg->AddObserver(vtkCommand::ProgressEvent, onProgress);
  csg->Update();
  progress.finish();
  if (*csg->GetLastError())
    throw std::runtime_error(csg->GetLastError());
  return csg->GetOutput();
}

vtkSmartPointer<vtkMultiBlockDataSet> loadRockSolids(
  const std::string& input, const std::array<int, 3>& resolution, std::string* colorsFromMap)
{
  const bool vtm = input.size() >= 4 && input.compare(input.size() - 4, 4, ".vtm") == 0;
  if (vtm)
  {
    if (!std::filesystem::is_regular_file(input))
      throw DocumentError(input, "", "cannot be opened");
    vtkNew<vtkXMLMultiBlockDataReader> reader;
    reader->SetFileName(input.c_str());
    reader->Update();
    vtkSmartPointer<vtkMultiBlockDataSet> solids = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
    if (!solids || solids->GetNumberOfBlocks() == 0)
      throw DocumentError(input, "", "is not a multiblock of rock solids");
    return solids;
  }
  MapModel m = loadMapModel(input);
  if (!m.anythingBuilt())
  {
    std::cerr << "error: " << input << ": no series of the map could be modelled\n";
    return nullptr;
  }
  if (colorsFromMap)
    *colorsFromMap = input;
  return meshRockSolids(m, resolution, input);
}
}
