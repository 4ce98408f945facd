#include "vtkPolylineCutRocks.h"

#include "MapModeller.h"
#include "PolylineCut.h"
#include "vtkPolylineCutFunction.h"
#include "UpstreamFilter.h"
#include "vtkRockSolidsFilter.h"
#include "vtkSampledModel.h"
#include "vtkSeriesCSG.h"

#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <exception>

vtkStandardNewMacro(vtkPolylineCutRocks);

vtkPolylineCutRocks::vtkPolylineCutRocks()
{
  this->Solids->SetInputData(this->Carrier);
}

vtkPolylineCutRocks::~vtkPolylineCutRocks() = default;

void vtkPolylineCutRocks::AddPolylinePoint(double x, double y)
{
  this->Polyline.push_back(x);
  this->Polyline.push_back(y);
  this->Modified();
}

void vtkPolylineCutRocks::RemoveAllPolylinePoints()
{
  if (this->Polyline.empty())
    return;
  this->Polyline.clear();
  this->Modified();
}

int vtkPolylineCutRocks::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMultiBlockDataSet* input = vtkMultiBlockDataSet::GetData(inputVector[0], 0);
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outputVector);
  this->LastError.clear();
  this->Cut = false;
  vtkSampledModel* carried = vtkSampledModel::GetFrom(input);
  // (Where the pipeline does not hand the data object's information down,
  // as ParaView's does not, the model is asked of the filter that made it,
  // upstream through any filters in between.)
  if (!carried)
    if (auto* solids = geosketch::upstreamFilter<vtkRockSolidsFilter>(this))
      carried = solids->GetSampledModel();
  if (!carried || !carried->Model)
  {
    this->LastError = "the input carries no geologic model: connect a vtkRockSolidsFilter";
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  geosketch::Polyline2 line;
  for (std::size_t i = 0; i + 1 < this->Polyline.size(); i += 2)
    line.emplace_back(this->Polyline[i], this->Polyline[i + 1]);
  if (line.empty())
  {
    try
    {
      if (const auto cut = geosketch::documentCut(*carried->Model->document, "the map"))
        line = cut->points();
    }
    catch (const std::exception& e)
    {
      this->LastError = e.what();
      vtkErrorMacro(<< this->LastError);
      return 0;
    }
  }
  if (line.empty())
  {
    vtkWarningMacro(<< "no polyline and no cut stroke in the map: the rocks are not cut");
    output->ShallowCopy(input);
    vtkSampledModel::SetOn(output, carried);
    return 1;
  }
  vtkNew<vtkPoints> points;
  for (const auto& p : line)
    points->InsertNextPoint(p.x(), p.y(), 0.0);
  // (Only a changed line marks the function modified: the same line keeps
  // the meshed rocks.)
  bool same = this->Function->GetPoints() && this->Function->GetPoints()->GetNumberOfPoints() == points->GetNumberOfPoints();
  for (vtkIdType i = 0; same && i < points->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    points->GetPoint(i, a);
    this->Function->GetPoints()->GetPoint(i, b);
    same = a[0] == b[0] && a[1] == b[1];
  }
  if (!same)
    this->Function->SetPoints(points);
  if (*this->Function->GetLastError())
  {
    this->LastError = std::string("the cut's polyline: ") + this->Function->GetLastError();
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  if (vtkSampledModel::GetFrom(this->Carrier) != carried)
  {
    vtkSampledModel::SetOn(this->Carrier, carried);
    this->Carrier->Modified();
  }
  this->Solids->SetCutFunction(this->Function);
  this->Solids->Update();
  if (*this->Solids->GetLastError())
  {
    this->LastError = this->Solids->GetLastError();
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  // The input's blocks, in its order, each cut (an empty block for a rock
  // the cut removes): so that the output has the input's structure, on
  // every process alike when the input is a piece of several.
  vtkMultiBlockDataSet* made = this->Solids->GetOutput();
  output->Initialize();
  output->SetNumberOfBlocks(input->GetNumberOfBlocks());
  for (unsigned int b = 0; b < input->GetNumberOfBlocks(); ++b)
  {
    const char* name = input->HasMetaData(b) ? input->GetMetaData(b)->Get(vtkCompositeDataSet::NAME()) : nullptr;
    vtkSmartPointer<vtkDataObject> block;
    for (unsigned int c = 0; name && c < made->GetNumberOfBlocks() && !block; ++c)
    {
      const char* other = made->HasMetaData(c) ? made->GetMetaData(c)->Get(vtkCompositeDataSet::NAME()) : nullptr;
      if (other && std::string(other) == name)
        block = made->GetBlock(c);
    }
    if (!block)
    {
      // (A rock the cut removes: its arrays kept, no cells, a volume of 0.)
      auto empty = vtkSmartPointer<vtkPolyData>::New();
      if (auto* given = vtkDataSet::SafeDownCast(input->GetBlock(b)))
      {
        empty->GetCellData()->CopyAllocate(given->GetCellData(), 0);
        empty->GetFieldData()->DeepCopy(given->GetFieldData());
        if (vtkDataArray* volume = empty->GetFieldData()->GetArray("Volume"))
          volume->SetTuple1(0, 0.0);
      }
      block = empty;
    }
    output->SetBlock(b, block);
    if (name)
      output->GetMetaData(b)->Set(vtkCompositeDataSet::NAME(), name);
  }
  vtkSampledModel::SetOn(output, carried);
  this->Cut = true;
  return 1;
}

void vtkPolylineCutRocks::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PolylinePoints: " << this->GetNumberOfPolylinePoints() << "\n";
}
