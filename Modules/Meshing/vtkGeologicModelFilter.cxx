#include "vtkGeologicModelFilter.h"

#include "MapModeller.h"
#include "ModelLegend.h"
#include "ModelSampler.h"
#include "SMPParallelFor.h"
#include "StrokePolyData.h"
#include "UpstreamFilter.h"
#include "vtkContactGraphFilter.h"
#include "vtkMapInterpretation.h"
#include "PieceRequests.h"
#include "vtkSampledModel.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <string>

vtkStandardNewMacro(vtkGeologicModelFilter);

struct vtkGeologicModelFilter::Internals
{
  geosketch::MapInterpreter Interpreter; // (for strokes that come without an interpretation)
  geosketch::MapModeller Modeller;
  geosketch::ModelSampler Sampler;
};

vtkGeologicModelFilter::vtkGeologicModelFilter()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(1);
}

vtkGeologicModelFilter::~vtkGeologicModelFilter() = default;

int vtkGeologicModelFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkGeologicModelFilter::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* out = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, std::max(this->Resolution[0], 2) - 1, 0, std::max(this->Resolution[1], 2) - 1, 0,
    std::max(this->Resolution[2], 2) - 1 };
  out->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  // A request for piece k of N (several processes) is answered with that
  // piece of the grid (GridPiece.h), not with an extent the pipeline chose.
  out->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(out, VTK_INT, 1);
  return 1;
}

int vtkGeologicModelFilter::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole document on every process: the model needs all of it (it is small).
  geosketch::askForWholeInput(inputVector[0]->GetInformationObject(0));
  return 1;
}

int vtkGeologicModelFilter::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  this->LastError.clear();
  this->AnythingBuilt = false;
  this->NumberOfSeriesSolved = this->NumberOfSeriesKept = this->NumberOfFaultsSolved = this->NumberOfSeriesSampled = 0;
  vtkSampledModel::SetOn(output, nullptr);
  vtkNew<vtkSampledModel> carried;
  try
  {
    for (int a = 0; a < 3; ++a)
      if (this->Resolution[a] < 2 || this->Resolution[a] > 2000)
        throw std::invalid_argument("the resolution needs 2 to 2000 points along each axis");
    // The document and its interpretation: as the contacts graph made them,
    // else from the strokes.
    std::shared_ptr<const geosketch::MapDocument> document;
    std::shared_ptr<const geosketch::MapInterpretation> interpretation;
    vtkMapInterpretation* given = vtkMapInterpretation::GetFrom(input);
    if (!given && !input->GetCellData()->GetAbstractArray("Pen"))
      // (Regions or contacts whose interpretation the pipeline did not hand on.)
      if (auto* contacts = geosketch::upstreamFilter<vtkContactGraphFilter>(this))
        given = contacts->GetInterpretation();
    if (given)
    {
      document = given->Document;
      interpretation = given->Interpretation;
    }
    else
    {
      document = std::make_shared<const geosketch::MapDocument>(geosketch::mapDocumentFromPolyData(input, "strokes"));
      interpretation = std::make_shared<const geosketch::MapInterpretation>(this->Internal->Interpreter.interpret(*document));
    }
    auto model = std::make_shared<geosketch::MapModel>(this->Internal->Modeller.model(document, interpretation));
    this->NumberOfSeriesSolved = static_cast<int>(this->Internal->Modeller.lastBuild().seriesSolved);
    this->NumberOfSeriesKept = static_cast<int>(this->Internal->Modeller.lastBuild().seriesKept);
    this->NumberOfFaultsSolved = static_cast<int>(this->Internal->Modeller.lastBuild().faultsSolved);
    this->AnythingBuilt = model->anythingBuilt();
    this->UpdateProgress(0.3);
    // (Nested parallelism on: the series and blocks are sampled at once,
    // each in parallel within. The thread count and backend stay the caller's.)
    // The piece asked for (the whole grid on one process).
    const auto [piece, pieces] = geosketch::requestedPiece(outputVector->GetInformationObject(0));
    const geosketch::GridPiece part = geosketch::gridPiece(
      this->Resolution[0], this->Resolution[1], this->Resolution[2], this->CoarseStep, piece, pieces);
    if (part.empty())
    {
      // (More processes than coarse cells across the grid: nothing here.)
      output->SetExtent(0, -1, 0, -1, 0, -1);
      output->GetPointData()->Initialize();
      carried->Model = std::move(model);
      carried->Legend = std::make_shared<const std::vector<geosketch::LegendRock>>(
        geosketch::modelLegend(*document, *interpretation, *carried->Model->model));
      vtkSampledModel::SetOn(output, carried);
      return 1;
    }
    std::shared_ptr<const geosketch::ModelSamples> samples;
    vtkSMPTools::LocalScope(
      vtkSMPTools::Config(vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend(), true),
      [&]()
      {
        samples = this->Internal->Sampler.sample(*model->model, part, this->CoarseStep, geosketch::smpFor);
      });
    this->NumberOfSeriesSampled = static_cast<int>(this->Internal->Sampler.lastSampling().seriesSampled);
    this->UpdateProgress(0.9);
    auto legend = std::make_shared<const std::vector<geosketch::LegendRock>>(
      geosketch::modelLegend(*document, *interpretation, *model->model));

    // The grid over the box.
    const geosketch::ModelGrid& grid = samples->grid;
    // (The piece's nodes in the whole grid's extent, the origin the whole
    // grid's: the pieces of several processes fit together.)
    output->SetExtent(part.nodes[0], part.nodes[1], part.nodes[2], part.nodes[3], part.nodes[4], part.nodes[5]);
    const Eigen::Vector3d origin = model->model->box().min;
    output->SetOrigin(origin.data());
    output->SetSpacing(grid.spacing.data());
    const vtkIdType n = static_cast<vtkIdType>(grid.boxNodes.size());
    const geosketch::GeologicModel& geology = *model->model;
    vtkNew<vtkIntArray> rock, block;
    rock->SetName("rock");
    rock->SetNumberOfValues(n);
    block->SetName("block");
    block->SetNumberOfValues(n);
    samples->rockLabels(geology, rock->GetPointer(0), geosketch::smpFor);
    const int nx = grid.resolution[0], ny = grid.resolution[1];
    vtkSMPTools::For(0, n,
      [&](vtkIdType from, vtkIdType to)
      {
        for (vtkIdType q = from; q < to; ++q)
        {
          const int i = static_cast<int>(q % nx), j = static_cast<int>((q / nx) % ny), k = static_cast<int>(q / (vtkIdType(nx) * ny));
          const std::size_t p = grid.index(i + 1, j + 1, k + 1);
          block->SetValue(q, static_cast<int>(samples->blocks->blockOfNode[p]));
          if (rock->GetValue(q) < 0)
            rock->SetValue(q, -1);
        }
      });
    vtkPointData* pd = output->GetPointData();
    pd->Initialize();
    for (std::size_t s = 0; s < geology.numberOfSeries(); ++s)
    {
      const geosketch::SeriesSamples* series = samples->series[s].get();
      if (!series)
        continue;
      vtkNew<vtkDoubleArray> values;
      values->SetName(("series" + std::to_string(interpretation->series[s].id)).c_str());
      values->SetNumberOfValues(n);
      double* v = values->GetPointer(0);
      vtkSMPTools::For(0, n,
        [&](vtkIdType from, vtkIdType to)
        {
          for (vtkIdType q = from; q < to; ++q)
          {
            const int i = static_cast<int>(q % nx), j = static_cast<int>((q / nx) % ny), k = static_cast<int>(q / (vtkIdType(nx) * ny));
            v[q] = series->own[grid.index(i + 1, j + 1, k + 1)];
          }
        });
      pd->AddArray(values);
    }
    pd->AddArray(block);
    pd->SetScalars(rock);

    vtkFieldData* fd = output->GetFieldData();
    fd->Initialize();
    vtkNew<vtkStringArray> names, patterns;
    names->SetName("RockNames");
    patterns->SetName("RockPatterns");
    vtkNew<vtkDoubleArray> colors;
    colors->SetName("RockColors");
    colors->SetNumberOfComponents(3);
    vtkNew<vtkIntArray> seriesOfRock, ranks;
    seriesOfRock->SetName("RockSeries");
    ranks->SetName("RockAgeRanks");
    for (const geosketch::LegendRock& r : *legend)
    {
      names->InsertNextValue(r.name);
      patterns->InsertNextValue(r.pattern);
      colors->InsertNextTuple(r.color.data());
      seriesOfRock->InsertNextValue(r.series);
      ranks->InsertNextValue(r.ageRank);
    }
    fd->AddArray(names);
    fd->AddArray(colors);
    fd->AddArray(patterns);
    fd->AddArray(seriesOfRock);
    fd->AddArray(ranks);
    for (const auto& e : model->report->errors)
      vtkWarningMacro(<< e);
    if (!this->AnythingBuilt)
      vtkWarningMacro(<< "no series of the map could be modelled");
    carried->Model = std::move(model);
    carried->Legend = std::move(legend);
    carried->Samples = std::move(samples);
  }
  catch (const std::exception& e)
  {
    this->LastError = e.what();
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  vtkSampledModel::SetOn(output, carried);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkGeologicModelFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->Resolution[0] << " " << this->Resolution[1] << " " << this->Resolution[2] << "\n";
  os << indent << "CoarseStep: " << this->CoarseStep << "\n";
}
