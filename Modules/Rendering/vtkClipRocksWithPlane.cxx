#include "vtkClipRocksWithPlane.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkClipClosedSurface.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include "SectionCaps.h"

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkClipRocksWithPlane);

vtkClipRocksWithPlane::vtkClipRocksWithPlane() = default;
vtkClipRocksWithPlane::~vtkClipRocksWithPlane() = default;

namespace
{
/// The surface clipped by the plane and closed by its section
/// (geosketch::clipWithPlane): into `piece`, its caps after its own
/// cells (the first `own`). False when the section's loops are not simple
/// (then `piece` is unchanged and `why` says what is wrong).
bool clipAndCap(
  vtkPolyData* surface, const double origin[3], const double normal[3], vtkPolyData* piece, vtkIdType* own, std::string* why)
{
  std::vector<geosketch::Point3> points(static_cast<std::size_t>(surface->GetNumberOfPoints()));
  for (vtkIdType p = 0; p < surface->GetNumberOfPoints(); ++p)
  {
    double x[3];
    surface->GetPoint(p, x);
    points[static_cast<std::size_t>(p)] = geosketch::Point3(x[0], x[1], x[2]);
  }
  // (Rock solids are triangles; a convex polygon would be fanned.)
  std::vector<std::array<std::int64_t, 3>> triangles;
  const vtkIdType* ids;
  vtkIdType count;
  vtkCellArray* polys = surface->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
    for (vtkIdType k = 1; k + 1 < count; ++k)
      triangles.push_back({ ids[0], ids[k], ids[k + 1] });
  geosketch::ClippedSurface clipped;
  try
  {
    clipped = geosketch::clipWithPlane(points, triangles, geosketch::Point3(origin[0], origin[1], origin[2]),
      geosketch::Point3(normal[0], normal[1], normal[2]));
  }
  catch (const std::invalid_argument& e)
  {
    *why = e.what();
    return false;
  }
  vtkNew<vtkPoints> out;
  out->SetDataTypeToDouble();
  out->SetNumberOfPoints(static_cast<vtkIdType>(clipped.points.size()));
  for (std::size_t p = 0; p < clipped.points.size(); ++p)
    out->SetPoint(static_cast<vtkIdType>(p), clipped.points[p].data());
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(static_cast<vtkIdType>(clipped.triangles.size()), 3 * static_cast<vtkIdType>(clipped.triangles.size()));
  for (const auto& t : clipped.triangles)
  {
    const vtkIdType tri[3] = { t[0], t[1], t[2] };
    cells->InsertNextCell(3, tri);
  }
  piece->Initialize();
  piece->SetPoints(out);
  piece->SetPolys(cells);
  *own = static_cast<vtkIdType>(clipped.capsFrom);
  return true;
}

/// Cell data `section`, all `value`.
void markSection(vtkPolyData* surface, unsigned char value)
{
  vtkNew<vtkUnsignedCharArray> section;
  section->SetName("section");
  section->SetNumberOfTuples(surface->GetNumberOfCells());
  section->FillValue(value);
  surface->GetCellData()->AddArray(section);
}
} // namespace

int vtkClipRocksWithPlane::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMultiBlockDataSet* input = vtkMultiBlockDataSet::GetData(inputVector[0]);
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector);
  if (!input || !output)
    return 0;
  double normal[3] = { this->Normal[0], this->Normal[1], this->Normal[2] };
  if (this->Clipping && vtkMath::Normalize(normal) == 0.0)
  {
    vtkErrorMacro(<< "the plane's normal is zero");
    return 0;
  }
  const unsigned int n = input->GetNumberOfBlocks();
  output->SetNumberOfBlocks(n);
  std::vector<vtkSmartPointer<vtkPolyData>> pieces(n);
  // vtkClipClosedSurface keeps the side its planes' normals point to: the
  // plane handed to it faces away from the removed part.
  const double kept[3] = { -normal[0], -normal[1], -normal[2] };
  // One block after the other: VTK pipelines are not run from several threads.
  for (unsigned int b = 0; b < n; ++b)
  {
    auto* surface = vtkPolyData::SafeDownCast(input->GetBlock(b));
    if (!surface)
      continue;
    auto piece = vtkSmartPointer<vtkPolyData>::New();
    if (!this->Clipping || surface->GetNumberOfCells() == 0)
    {
      piece->ShallowCopy(surface);
      markSection(piece, 0);
    }
    else
    {
      // The surface on the kept side (its crossed triangles cut, a point
      // on the plane kept as it is), then the caps (clipWithPlane).
      vtkIdType own = 0;
      std::string why;
      if (!clipAndCap(surface, this->Origin, normal, piece, &own, &why))
      {
        // Loops that are not simple (the surface crosses itself at the
        // plane): vtkClipClosedSurface's own caps, as well as it can.
        vtkWarningMacro(<< "block " << b << ": " << why << "; capped by vtkClipClosedSurface");
        vtkNew<vtkPlane> plane;
        plane->SetOrigin(this->Origin);
        plane->SetNormal(kept[0], kept[1], kept[2]);
        vtkNew<vtkPlaneCollection> planes;
        planes->AddItem(plane);
        vtkNew<vtkClipClosedSurface> capped;
        capped->SetInputData(surface);
        capped->SetClippingPlanes(planes);
        capped->GenerateFacesOn();
        capped->GenerateOutlineOff();
        capped->SetScalarModeToLabels(); // cell scalars: 0 the surface, 1 the new faces
        capped->PassPointDataOff();
        capped->Update();
        piece->ShallowCopy(capped->GetOutput());
      }
      vtkDataArray* labels = piece->GetCellData()->GetScalars();
      vtkNew<vtkUnsignedCharArray> section;
      section->SetName("section");
      section->SetNumberOfTuples(piece->GetNumberOfCells());
      for (vtkIdType c = 0; c < piece->GetNumberOfCells(); ++c)
        section->SetValue(c, labels ? labels->GetTuple1(c) != 0 : c >= own);
      // The rock's own cell data (one value per rock: `rock`, `series`)
      // on every cell, the caps included.
      vtkNew<vtkCellData> cells;
      vtkCellData* from = surface->GetCellData();
      for (int a = 0; a < from->GetNumberOfArrays(); ++a)
      {
        vtkAbstractArray* array = from->GetAbstractArray(a);
        if (!array || !array->GetName() || array->GetNumberOfTuples() == 0)
          continue;
        vtkSmartPointer<vtkAbstractArray> copy = vtk::TakeSmartPointer(array->NewInstance());
        copy->SetName(array->GetName());
        copy->SetNumberOfComponents(array->GetNumberOfComponents());
        copy->SetNumberOfTuples(piece->GetNumberOfCells());
        for (vtkIdType c = 0; c < piece->GetNumberOfCells(); ++c)
          copy->SetTuple(c, 0, array);
        cells->AddArray(copy);
      }
      cells->AddArray(section);
      piece->GetCellData()->ShallowCopy(cells);
    }
    piece->GetFieldData()->ShallowCopy(surface->GetFieldData());
    pieces[b] = piece;
  }
  for (unsigned int b = 0; b < n; ++b)
  {
    if (input->HasMetaData(b))
      output->GetMetaData(b)->Copy(input->GetMetaData(b));
    output->SetBlock(b, pieces[b]);
  }
  return 1;
}

void vtkClipRocksWithPlane::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Origin: " << this->Origin[0] << " " << this->Origin[1] << " " << this->Origin[2] << "\n";
  os << indent << "Normal: " << this->Normal[0] << " " << this->Normal[1] << " " << this->Normal[2] << "\n";
  os << indent << "Clipping: " << (this->Clipping ? "On" : "Off") << "\n";
}
