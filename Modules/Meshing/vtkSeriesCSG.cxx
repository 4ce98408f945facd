#include "vtkSeriesCSG.h"

#include "GeologicModel.h"
#include "MapDocumentIO.h"
#include "MapInterpretation.h"
#include "RockSolids.h"
#include "RockVolumes.h"
#include "SMPParallelFor.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIdTypeArray.h"
#include "vtkImplicitFunction.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkCellType.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSeriesCSG);

namespace
{
/// Points as one contiguous copy (Point3 is three packed doubles).
template <class Allocator>
vtkSmartPointer<vtkPoints> pointsOf(const std::vector<geosketch::Point3, Allocator>& from)
{
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(static_cast<vtkIdType>(from.size()));
  static_assert(sizeof(geosketch::Point3) == 3 * sizeof(double), "Point3 is three packed doubles");
  if (!from.empty())
    std::copy_n(from.front().data(), 3 * from.size(), coordinates->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  return points;
}

/// Cells of K points each, as VTK's offsets and connectivity.
template <std::size_t K, class Allocator>
vtkSmartPointer<vtkCellArray> cellsOf(const std::vector<std::array<std::int64_t, K>, Allocator>& from)
{
  const vtkIdType n = static_cast<vtkIdType>(from.size());
  const vtkIdType k = static_cast<vtkIdType>(K);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(k * n);
  vtkIdType* offset = offsets->GetPointer(0);
  vtkIdType* connection = connectivity->GetPointer(0);
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType c = begin; c < end; ++c)
      {
        offset[c] = k * c;
        std::copy_n(from[static_cast<std::size_t>(c)].data(), K, connection + k * c);
      }
    });
  offset[n] = k * n;
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  return cells;
}

/// Cell data `rock` and `series`, field data `Volume` and `AgeRank`.
void addRockArrays(vtkDataSet* block, const std::string& name, int series, double volume, int ageRank)
{
  const vtkIdType n = block->GetNumberOfCells();
  vtkNew<vtkStringArray> rock;
  rock->SetName("rock");
  rock->SetNumberOfValues(n);
  vtkNew<vtkIntArray> seriesIds;
  seriesIds->SetName("series");
  seriesIds->SetNumberOfValues(n);
  for (vtkIdType c = 0; c < n; ++c)
  {
    rock->SetValue(c, name);
    seriesIds->SetValue(c, series);
  }
  block->GetCellData()->AddArray(rock);
  block->GetCellData()->AddArray(seriesIds);
  vtkNew<vtkDoubleArray> enclosed;
  enclosed->SetName("Volume");
  enclosed->InsertNextValue(volume);
  block->GetFieldData()->AddArray(enclosed);
  vtkNew<vtkIntArray> rank;
  rank->SetName("AgeRank");
  rank->InsertNextValue(ageRank);
  block->GetFieldData()->AddArray(rank);
}
}

vtkSeriesCSG::vtkSeriesCSG()
{
  this->SetNumberOfInputPorts(0);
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

void vtkSeriesCSG::SetModel(std::shared_ptr<const geosketch::GeologicModel> model, std::vector<int> seriesIds)
{
  this->Model = std::move(model);
  this->SeriesIds = std::move(seriesIds);
  this->Modified();
}

int vtkSeriesCSG::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector);
  this->LastError.clear();
  try
  {
    std::shared_ptr<const geosketch::GeologicModel> built = this->Model;
    std::vector<int> ids = this->SeriesIds;
    if (!built)
    {
      const geosketch::MapDocument doc = geosketch::readMapDocument(this->FileName);
      const geosketch::MapInterpretation in = geosketch::interpretMap(doc);
      this->UpdateProgress(0.05);
      geosketch::GeologicModelReport report;
      built = std::make_shared<geosketch::GeologicModel>(geosketch::GeologicModel::build(doc, in, &report));
      bool any = false;
      for (const auto& s : report.series)
        any = any || s.built;
      if (!any)
        throw std::runtime_error(this->FileName + ": no series of the map could be modelled");
      ids.clear();
      for (const auto& s : in.series)
        ids.push_back(s.id);
    }
    const geosketch::GeologicModel& model = *built;
    this->UpdateProgress(0.2);
    geosketch::RockSolidsOptions options;
    options.nx = this->Resolution[0];
    options.ny = this->Resolution[1];
    options.nz = this->Resolution[2];
    if (vtkImplicitFunction* cut = this->CutFunction)
      options.cut = [cut](const geosketch::Point3& x, Eigen::Vector3d* g)
      {
        double p[3] = { x.x(), x.y(), x.z() };
        if (g)
          cut->FunctionGradient(p, g->data());
        return cut->FunctionValue(p);
      };
    // (Nested parallelism on: the rocks are built in parallel, and the loops
    // within each rock too, so one large rock does not run on one thread
    // while the others wait. The thread count and backend stay the caller's.)
    std::vector<geosketch::RockSolid> solids;
    vtkSMPTools::LocalScope(
      vtkSMPTools::Config(vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend(), true),
      [&]() { solids = geosketch::rockSolids(model, options, geosketch::smpFor); });
    this->UpdateProgress(0.9);

    // Every rock's place in the age order of the whole model (oldest 0):
    // series by age, each oldest rock first.
    std::vector<int> ageRank(model.rockNames().size(), 0);
    {
      int next = 0;
      for (int s : model.seriesByAge())
        for (int r = 0; r < static_cast<int>(model.rockNames().size()); ++r)
          if (model.seriesOfRock(r) == s)
            ageRank[static_cast<std::size_t>(r)] = next++;
    }
    const std::size_t rocks = solids.size();
    output->SetNumberOfBlocks(static_cast<unsigned int>(this->Volume ? 2 * rocks : rocks));
    for (std::size_t b = 0; b < rocks; ++b)
    {
      const auto& solid = solids[b];
      const std::string& name = model.rockNames()[static_cast<std::size_t>(solid.rock)];
      const int id = static_cast<std::size_t>(solid.series) < ids.size() ? ids[static_cast<std::size_t>(solid.series)] : solid.series;
      const int rank = ageRank[static_cast<std::size_t>(solid.rock)];
      vtkNew<vtkPolyData> surface;
      surface->SetPoints(pointsOf(solid.mesh.points));
      surface->SetPolys(cellsOf(solid.mesh.triangles));
      addRockArrays(surface, name, id, solid.volume, rank);
      output->SetBlock(static_cast<unsigned int>(b), surface);
      output->GetMetaData(static_cast<unsigned int>(b))->Set(vtkCompositeDataSet::NAME(), name.c_str());
    }
    if (this->Volume)
    {
      // The rocks are meshed in parallel (Mesh_3 itself is sequential
      // here), the largest surfaces first so that the last to start are
      // the quick ones.
      geosketch::RockVolumeOptions volumeOptions;
      volumeOptions.sizeFactor = this->VolumeSizeFactor;
      std::vector<std::size_t> order(rocks);
      for (std::size_t b = 0; b < rocks; ++b)
        order[b] = b;
      std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y)
        { return solids[x].mesh.triangles.size() > solids[y].mesh.triangles.size(); });
      std::vector<geosketch::TetrahedralMesh> volumes(rocks);
      std::vector<std::string> errors(rocks);
      vtkSMPTools::For(0, static_cast<vtkIdType>(rocks), 1, [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType k = begin; k < end; ++k)
          {
            const std::size_t b = order[static_cast<std::size_t>(k)];
            try
            {
              volumes[b] = geosketch::tetrahedralize(solids[b].mesh, volumeOptions);
            }
            catch (const std::exception& e)
            {
              errors[b] = e.what();
            }
          }
        });
      for (std::size_t b = 0; b < rocks; ++b)
      {
        const auto& solid = solids[b];
        const std::string& name = model.rockNames()[static_cast<std::size_t>(solid.rock)];
        if (!errors[b].empty())
          throw std::runtime_error("rock " + name + ": " + errors[b]);
        const geosketch::TetrahedralMesh& tetrahedra = volumes[b];
        vtkNew<vtkUnstructuredGrid> grid;
        grid->SetPoints(pointsOf(tetrahedra.points));
        grid->SetCells(VTK_TETRA, cellsOf(tetrahedra.tetrahedra));
        const int id = static_cast<std::size_t>(solid.series) < ids.size() ? ids[static_cast<std::size_t>(solid.series)] : solid.series;
        addRockArrays(grid, name, id, geosketch::tetrahedraVolume(tetrahedra), ageRank[static_cast<std::size_t>(solid.rock)]);
        const auto block = static_cast<unsigned int>(rocks + b);
        output->SetBlock(block, grid);
        output->GetMetaData(block)->Set(vtkCompositeDataSet::NAME(), (name + " (volume)").c_str());
      }
      this->UpdateProgress(1.0);
    }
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
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "Resolution: " << this->Resolution[0] << " " << this->Resolution[1] << " " << this->Resolution[2]
     << "\n";
  os << indent << "Volume: " << (this->Volume ? "On" : "Off") << "\n";
  os << indent << "VolumeSizeFactor: " << this->VolumeSizeFactor << "\n";
  os << indent << "CutFunction: " << this->CutFunction << "\n";
}
