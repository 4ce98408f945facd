#include "MapModel.h"

#include "CommandLine.h"
#include "MapDocumentIO.h"
#include "Progress.h"

#include "DocumentError.h"
#include "RockSolids.h"
#include "StrokePolyData.h"

#include "vtkCallbackCommand.h"
#include "vtkContactGraphFilter.h"
#include "vtkGeologicModelFilter.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSampledModel.h"
#include "vtkSeriesCSG.h"
#include "vtkXMLMultiBlockDataReader.h"

#include "vtkImageData.h"

#include <filesystem>
#include <iostream>
#include <regex>

namespace geosketch::cli
{
namespace
{
/// Moves a progress bar with an algorithm's ProgressEvent while it lives.
class Following
{
public:
  Following(vtkAlgorithm* algorithm, Progress& progress)
    : Algorithm(algorithm)
  {
    vtkNew<vtkCallbackCommand> onProgress;
    onProgress->SetClientData(&progress);
    onProgress->SetCallback([](vtkObject* caller, unsigned long, void* client, void*)
      { static_cast<Progress*>(client)->update(static_cast<vtkAlgorithm*>(caller)->GetProgress()); });
    Tag = algorithm->AddObserver(vtkCommand::ProgressEvent, onProgress);
  }
  ~Following() { Algorithm->RemoveObserver(Tag); }
  Following(const Following&) = delete;
  Following& operator=(const Following&) = delete;

private:
  vtkAlgorithm* Algorithm;
  unsigned long Tag = 0;
};

/// The model the model stage made, after it updated.
std::shared_ptr<const geosketch::MapModel> modelOf(vtkGeologicModelFilter* model)
{
  if (*model->GetLastError())
    throw std::runtime_error(model->GetLastError());
  vtkSampledModel* carried = vtkSampledModel::GetFrom(model->GetOutput());
  if (!carried || !carried->Model)
    throw std::runtime_error("the model stage made no model");
  return carried->Model;
}
}

bool MapModel::anythingBuilt() const
{
  return map && map->anythingBuilt();
}

MapModel loadMapModel(const std::string& path, const std::array<int, 3>& resolution)
{
  std::vector<std::string> warnings;
  MapDocument document = readMapDocument(path, &warnings);
  return loadMapModel(path, std::move(document), warnings, resolution);
}

MapModel loadMapModel(const std::string& path, MapDocument document, const std::vector<std::string>& warnings,
  const std::array<int, 3>& resolution)
{
  MapModel m;
  m.document = std::move(document);
  m.strokes = vtkSmartPointer<vtkPolyData>::New();
  mapDocumentToPolyData(m.document, m.strokes);
  m.contacts = vtkSmartPointer<vtkContactGraphFilter>::New();
  m.contacts->SetInputData(m.strokes);
  m.model = vtkSmartPointer<vtkGeologicModelFilter>::New();
  m.model->SetInputConnection(m.contacts->GetOutputPort(0));
  m.model->SetResolution(resolution[0], resolution[1], resolution[2]);
  {
    Progress progress("modelling " + path);
    const Following following(m.model, progress);
    m.model->Update();
    progress.finish();
  }
  if (*m.contacts->GetLastError())
    throw DocumentError(path, "", m.contacts->GetLastError());
  m.map = modelOf(m.model);
  printWarnings(warnings);
  printWarnings(m.map->interpretation->warnings);
  printWarnings(m.map->report->warnings);
  printWarnings(m.map->report->errors);
  return m;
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

vtkSmartPointer<vtkMultiBlockDataSet> meshRockSolids(MapModel& m, const std::array<int, 3>& resolution,
  const std::string& label, vtkImplicitFunction* cut, bool volume)
{
  try
  {
    checkRockSolidsMemory(*m.map->model, resolution[0], resolution[1], resolution[2]);
  }
  catch (const std::length_error& e)
  {
    throw DocumentError("--resolution", "", e.what());
  }
  m.model->SetResolution(resolution[0], resolution[1], resolution[2]);
  if (!m.solids)
  {
    m.solids = vtkSmartPointer<vtkSeriesCSG>::New();
    m.solids->SetInputConnection(m.model->GetOutputPort());
  }
  m.solids->SetCutFunction(cut);
  m.solids->SetVolume(volume);
  {
    Progress progress("meshing " + label);
    const Following following(m.solids, progress);
    m.solids->Update();
    progress.finish();
  }
  m.map = modelOf(m.model);
  if (*m.solids->GetLastError())
    throw std::runtime_error(m.solids->GetLastError());
  return m.solids->GetOutput();
}

vtkSmartPointer<vtkMultiBlockDataSet> readRockSolidsFile(const std::string& path)
{
  if (!std::filesystem::is_regular_file(path))
    throw DocumentError(path, "", "cannot be opened");
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkMultiBlockDataSet> solids = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  if (!solids || solids->GetNumberOfBlocks() == 0)
    throw DocumentError(path, "", "is not a multiblock of rock solids");
  return solids;
}
}
