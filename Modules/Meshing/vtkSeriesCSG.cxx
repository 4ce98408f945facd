#include "vtkSeriesCSG.h"

#include "GridPiece.h"

#include "MapModeller.h"
#include "ModelLegend.h"
#include "ModelSampler.h"
#include "RockMesher.h"
#include "RockSolidBlocks.h"
#include "RockVolumes.h"
#include "SMPParallelFor.h"
#include "vtkSampledModel.h"

#include "vtkImageData.h"
#include "vtkImplicitFunction.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSeriesCSG);

struct vtkSeriesCSG::Internals
{
  geosketch::RockMesher Mesher;
};

vtkSeriesCSG::vtkSeriesCSG()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(1);
}

vtkSeriesCSG::~vtkSeriesCSG()
{
  this->SetCutFunction(nullptr);
}

vtkCxxSetObjectMacro(vtkSeriesCSG, CutFunction, vtkImplicitFunction);

vtkMTimeType vtkSeriesCSG::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->CutFunction)
    t = std::max(t, this->CutFunction->GetMTime());
  return t;
}

int vtkSeriesCSG::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkSeriesCSG::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector);
  this->LastError.clear();
  this->NumberOfRocksMeshed = this->NumberOfRocksKept = 0;
  try
  {
    vtkSampledModel* carried = vtkSampledModel::GetFrom(input);
    if (!carried || !carried->Model)
      throw std::runtime_error("the input carries no geologic model: connect a vtkGeologicModelFilter");
    if (!carried->Samples)
    {
      // (A piece of the grid with no nodes: more processes than it has room for.)
      output->Initialize();
      this->UpdateProgress(1.0);
      return 1;
    }
    const geosketch::MapModel& map = *carried->Model;
    if (!map.anythingBuilt())
      throw std::runtime_error("no series of the map could be modelled");
    const geosketch::GeologicModel& model = *map.model;
    geosketch::RockSolidsOptions options;
    if (vtkImplicitFunction* cut = this->CutFunction)
    {
      options.cut = [cut](const geosketch::Point3& x, Eigen::Vector3d* g)
      {
        double p[3] = { x.x(), x.y(), x.z() };
        if (g)
          cut->FunctionGradient(p, g->data());
        return cut->FunctionValue(p);
      };
      options.cutId = static_cast<std::uint64_t>(cut->GetMTime());
    }
    this->UpdateProgress(0.1);
    // (Nested parallelism on: the rocks are meshed in parallel, and the
    // loops within each rock too, so one large rock does not run on one
    // thread while the others wait. The thread count and backend stay the
    // caller's.)
    geosketch::SharedRockSolids solids;
    geosketch::RockSolidsReport report;
    vtkSMPTools::LocalScope(
      vtkSMPTools::Config(vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend(), true),
      [&]() { solids = this->Internal->Mesher.mesh(model, *carried->Samples, options, geosketch::smpFor, &report); });
    this->NumberOfRocksMeshed = static_cast<int>(report.meshedRocks.size());
    this->NumberOfRocksKept = static_cast<int>(report.rocksKept);
    this->UpdateProgress(0.9);
    std::vector<geosketch::TetrahedralMesh> volumes;
    if (this->Volume)
    {
      // The rocks are meshed in parallel (Mesh_3 itself is sequential
      // here), the largest surfaces first so that the last to start are
      // the quick ones.
      geosketch::RockVolumeOptions volumeOptions;
      volumeOptions.sizeFactor = this->VolumeSizeFactor;
      const std::size_t rocks = solids.size();
      std::vector<std::size_t> order(rocks);
      for (std::size_t b = 0; b < rocks; ++b)
        order[b] = b;
      std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y)
        { return solids[x]->mesh.triangles.size() > solids[y]->mesh.triangles.size(); });
      volumes.resize(rocks);
      std::vector<std::string> errors(rocks);
      vtkSMPTools::For(0, static_cast<vtkIdType>(rocks), 1, [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType k = begin; k < end; ++k)
          {
            const std::size_t b = order[static_cast<std::size_t>(k)];
            try
            {
              volumes[b] = geosketch::tetrahedralize(solids[b]->mesh, volumeOptions);
            }
            catch (const std::exception& e)
            {
              errors[b] = e.what();
            }
          }
        });
      for (std::size_t b = 0; b < rocks; ++b)
        if (!errors[b].empty())
          throw std::runtime_error("rock " + model.rockNames()[static_cast<std::size_t>(solids[b]->rock)] + ": " + errors[b]);
    }
    // A piece of the grid (one process of several): its solids are closed
    // at the piece's faces too; the caps inside the model box are dropped,
    // so that the pieces' surfaces together are the whole grid's. (Volume
    // stays the piece's share of the rock: the pieces' volumes add up.)
    const geosketch::GridPiece& piece = carried->Samples->piece;
    if (!piece.isWhole())
      for (auto& solid : solids)
      {
        auto open = std::make_shared<geosketch::RockSolid>(*solid);
        geosketch::dropInnerCaps(open->mesh, piece, model.box());
        solid = std::move(open);
      }
    geosketch::rockSolidBlocks(solids, *carried->Legend, output, this->Volume ? &volumes : nullptr);
  }
  catch (const std::exception& e)
  {
    this->LastError = e.what();
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkSeriesCSG::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Volume: " << (this->Volume ? "On" : "Off") << "\n";
  os << indent << "VolumeSizeFactor: " << this->VolumeSizeFactor << "\n";
  os << indent << "CutFunction: " << this->CutFunction << "\n";
}
