#include "vtkSeriesCSG.h"

#include "GeologicModel.h"
#include "MapDocumentIO.h"
#include "MapInterpretation.h"
#include "RockSolids.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include <algorithm>
#include "vtkInformationVector.h"
#include "vtkIdTypeArray.h"
#include "vtkImplicitFunction.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"

vtkStandardNewMacro(vtkSeriesCSG);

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
    options.snap = this->Snap;
    if (vtkImplicitFunction* cut = this->CutFunction)
      options.cut = [cut](const geosketch::Point3& x, Eigen::Vector3d* g)
      {
        double p[3] = { x.x(), x.y(), x.z() };
        if (g)
          cut->FunctionGradient(p, g->data());
        return cut->FunctionValue(p);
      };
    const geosketch::ParallelFor parallel =
      [](std::size_t count, const std::function<void(std::size_t, std::size_t)>& body)
    {
      vtkSMPTools::For(0, static_cast<vtkIdType>(count), [&](vtkIdType b, vtkIdType e)
        { body(static_cast<std::size_t>(b), static_cast<std::size_t>(e)); });
    };
    const auto solids = geosketch::rockSolids(model, options, parallel);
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
    output->SetNumberOfBlocks(static_cast<unsigned int>(solids.size()));
    for (std::size_t b = 0; b < solids.size(); ++b)
    {
      const auto& solid = solids[b];
      const std::string& name = model.rockNames()[static_cast<std::size_t>(solid.rock)];
      vtkNew<vtkPolyData> surface;
      // Straight copies into VTK's arrays (points are 3 doubles, triangles
      // 3 int64 ids, both contiguous).
      vtkNew<vtkDoubleArray> coordinates;
      coordinates->SetNumberOfComponents(3);
      coordinates->SetNumberOfTuples(static_cast<vtkIdType>(solid.mesh.points.size()));
      static_assert(sizeof(geosketch::Point3) == 3 * sizeof(double), "Point3 is three packed doubles");
      std::copy_n(solid.mesh.points.front().data(), 3 * solid.mesh.points.size(), coordinates->GetPointer(0));
      vtkNew<vtkPoints> points;
      points->SetData(coordinates);
      const vtkIdType n = static_cast<vtkIdType>(solid.mesh.triangles.size());
      vtkNew<vtkIdTypeArray> offsets, connectivity;
      offsets->SetNumberOfValues(n + 1);
      connectivity->SetNumberOfValues(3 * n);
      vtkIdType* offset = offsets->GetPointer(0);
      vtkIdType* connection = connectivity->GetPointer(0);
      vtkSMPTools::For(0, n,
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType c = begin; c < end; ++c)
          {
            const auto& t = solid.mesh.triangles[static_cast<std::size_t>(c)];
            offset[c] = 3 * c;
            connection[3 * c] = t[0], connection[3 * c + 1] = t[1], connection[3 * c + 2] = t[2];
          }
        });
      offset[n] = 3 * n;
      vtkNew<vtkCellArray> triangles;
      triangles->SetData(offsets, connectivity);
      surface->SetPoints(points);
      surface->SetPolys(triangles);
      vtkNew<vtkStringArray> rock;
      rock->SetName("rock");
      rock->SetNumberOfValues(n);
      vtkNew<vtkIntArray> series;
      series->SetName("series");
      series->SetNumberOfValues(n);
      const int id = static_cast<std::size_t>(solid.series) < ids.size() ? ids[static_cast<std::size_t>(solid.series)] : solid.series;
      for (vtkIdType c = 0; c < n; ++c)
      {
        rock->SetValue(c, name);
        series->SetValue(c, id);
      }
      surface->GetCellData()->AddArray(rock);
      surface->GetCellData()->AddArray(series);
      vtkNew<vtkDoubleArray> volume;
      volume->SetName("Volume");
      volume->InsertNextValue(solid.volume);
      surface->GetFieldData()->AddArray(volume);
      vtkNew<vtkIntArray> rank;
      rank->SetName("AgeRank");
      rank->InsertNextValue(ageRank[static_cast<std::size_t>(solid.rock)]);
      surface->GetFieldData()->AddArray(rank);
      output->SetBlock(static_cast<unsigned int>(b), surface);
      output->GetMetaData(static_cast<unsigned int>(b))->Set(vtkCompositeDataSet::NAME(), name.c_str());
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
  os << indent << "Snap: " << (this->Snap ? "On" : "Off") << "\n";
  os << indent << "CutFunction: " << this->CutFunction << "\n";
}
