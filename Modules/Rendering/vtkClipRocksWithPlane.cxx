#include "vtkClipRocksWithPlane.h"

#include "vtkCellData.h"
#include "vtkClipClosedSurface.h"
#include "vtkPointData.h"
#include "vtkPolyDataPlaneClipper.h"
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
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include "SectionCaps.h"

#include <map>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkClipRocksWithPlane);

vtkClipRocksWithPlane::vtkClipRocksWithPlane() = default;
vtkClipRocksWithPlane::~vtkClipRocksWithPlane() = default;

namespace
{
/// Closes `cut` (a closed surface clipped by a plane, its polygons open
/// along the plane) with caps on the open edges' points, triangulated in
/// the plane (SectionCaps.h) and facing `normal`. False when the open
/// edges do not form simple loops (then `cut` is unchanged).
bool capSection(vtkPolyData* cut, const double normal[3], std::string* why)
{
  // The open edges: used by one polygon only.
  std::map<std::pair<vtkIdType, vtkIdType>, int> uses;
  vtkCellArray* polys = cut->GetPolys();
  const vtkIdType* ids;
  vtkIdType count;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
    for (vtkIdType k = 0; k < count; ++k)
    {
      const vtkIdType a = ids[k], b = ids[(k + 1) % count];
      ++uses[{ std::min(a, b), std::max(a, b) }];
    }
  std::vector<std::pair<std::int64_t, std::int64_t>> segments;
  std::map<vtkIdType, std::int64_t> local;
  std::vector<vtkIdType> global;
  auto index = [&](vtkIdType p)
  {
    const auto it = local.emplace(p, static_cast<std::int64_t>(global.size()));
    if (it.second)
      global.push_back(p);
    return it.first->second;
  };
  for (const auto& [edge, n] : uses)
    if (n == 1)
      segments.emplace_back(index(edge.first), index(edge.second));
  if (segments.empty())
    return true;
  // The plane's coordinates: u, v with u x v = normal (the caps face it).
  double u[3], v[3], w[3] = { normal[0], normal[1], normal[2] };
  vtkMath::Normalize(w);
  vtkMath::Perpendiculars(w, u, v, 0.0);
  std::vector<geosketch::Point2> points(global.size());
  for (std::size_t k = 0; k < global.size(); ++k)
  {
    double x[3];
    cut->GetPoint(global[k], x);
    points[k] = geosketch::Point2(vtkMath::Dot(x, u), vtkMath::Dot(x, v));
  }
  std::vector<std::array<std::int64_t, 3>> caps;
  try
  {
    caps = geosketch::capSection(points, segments);
  }
  catch (const std::invalid_argument& e)
  {
    *why = e.what();
    return false;
  }
  double uv[3];
  vtkMath::Cross(u, v, uv);
  const bool flip = vtkMath::Dot(uv, normal) < 0; // (Perpendiculars makes w x u = v, so u x v = w)
  for (const auto& t : caps)
  {
    const vtkIdType tri[3] = { global[static_cast<std::size_t>(t[0])], global[static_cast<std::size_t>(flip ? t[2] : t[1])],
      global[static_cast<std::size_t>(flip ? t[1] : t[2])] };
    polys->InsertNextCell(3, tri);
  }
  polys->Modified();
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
      vtkNew<vtkPlane> plane;
      plane->SetOrigin(this->Origin);
      plane->SetNormal(kept[0], kept[1], kept[2]);
      vtkNew<vtkPlaneCollection> planes;
      planes->AddItem(plane);
      // The surface on the kept side (its crossed triangles cut, the new
      // points on shared edges shared), then the caps (capSection).
      vtkNew<vtkPolyDataPlaneClipper> clip;
      clip->SetInputData(surface);
      clip->SetPlane(plane);
      clip->CappingOff();
      clip->ClippingLoopsOff();
      clip->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
      clip->Update();
      piece->DeepCopy(clip->GetOutput());
      // (Point data would shade the flat caps as the surface; the cell data
      // is made below.)
      piece->GetPointData()->Initialize();
      piece->GetCellData()->Initialize();
      const vtkIdType own = piece->GetNumberOfCells();
      std::string why;
      if (!capSection(piece, normal, &why))
      {
        // Loops that are not simple (the surface crosses itself at the
        // plane): vtkClipClosedSurface's own caps, as well as it can.
        vtkWarningMacro(<< "block " << b << ": " << why << "; capped by vtkClipClosedSurface");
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
