#include "vtkClipRocksWithPlane.h"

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
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <vector>

vtkStandardNewMacro(vtkClipRocksWithPlane);

vtkClipRocksWithPlane::vtkClipRocksWithPlane() = default;
vtkClipRocksWithPlane::~vtkClipRocksWithPlane() = default;

namespace
{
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
      vtkNew<vtkClipClosedSurface> clip;
      clip->SetInputData(surface);
      clip->SetClippingPlanes(planes);
      clip->GenerateFacesOn();
      clip->GenerateOutlineOff();
      clip->SetScalarModeToLabels(); // cell scalars: 0 the surface, 1 the new
                                     // faces
      clip->PassPointDataOff();      // point normals would shade the flat caps as
                                     // the surface
      clip->Update();
      piece->ShallowCopy(clip->GetOutput());
      vtkDataArray* labels = piece->GetCellData()->GetScalars();
      vtkNew<vtkUnsignedCharArray> section;
      section->SetName("section");
      section->SetNumberOfTuples(piece->GetNumberOfCells());
      for (vtkIdType c = 0; c < piece->GetNumberOfCells(); ++c)
        section->SetValue(c, labels && labels->GetTuple1(c) != 0 ? 1 : 0);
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
