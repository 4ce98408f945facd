#include "vtkExplodeRocks.h"

#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <limits>

vtkStandardNewMacro(vtkExplodeRocks);

vtkExplodeRocks::vtkExplodeRocks() = default;
vtkExplodeRocks::~vtkExplodeRocks() = default;

int vtkExplodeRocks::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMultiBlockDataSet* input = vtkMultiBlockDataSet::GetData(inputVector[0]);
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector);
  if (!input || !output)
    return 0;
  // The base of the model: the lowest point of all rocks.
  double base = std::numeric_limits<double>::infinity();
  for (unsigned int b = 0; b < input->GetNumberOfBlocks(); ++b)
    if (auto* surface = vtkPolyData::SafeDownCast(input->GetBlock(b)))
      if (surface->GetNumberOfPoints() > 0)
        base = std::min(base, surface->GetBounds()[4]);
  output->SetNumberOfBlocks(input->GetNumberOfBlocks());
  for (unsigned int b = 0; b < input->GetNumberOfBlocks(); ++b)
  {
    auto* surface = vtkPolyData::SafeDownCast(input->GetBlock(b));
    if (input->HasMetaData(b))
      output->GetMetaData(b)->Copy(input->GetMetaData(b));
    if (!surface)
      continue;
    int rank = static_cast<int>(b);
    if (vtkDataArray* r = surface->GetFieldData()->GetArray("AgeRank"))
      rank = static_cast<int>(r->GetTuple1(0));
    vtkNew<vtkPolyData> moved;
    moved->ShallowCopy(surface);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    const vtkIdType n = surface->GetNumberOfPoints();
    points->SetNumberOfPoints(n);
    const double lift = this->Gap * rank, scale = this->ZScale;
    vtkPoints* from = surface->GetPoints();
    vtkSMPTools::For(0, n,
      [&](vtkIdType begin, vtkIdType end)
      {
        double p[3];
        for (vtkIdType i = begin; i < end; ++i)
        {
          from->GetPoint(i, p);
          p[2] = base + (p[2] - base) * scale + lift;
          points->SetPoint(i, p);
        }
      });
    moved->SetPoints(points);
    output->SetBlock(b, moved);
  }
  return 1;
}

void vtkExplodeRocks::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Gap: " << this->Gap << "\n";
  os << indent << "ZScale: " << this->ZScale << "\n";
}
