#include "vtkLithologyPatternSource.h"

#include "LithologyPatterns.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <stdexcept>

vtkStandardNewMacro(vtkLithologyPatternSource);

vtkLithologyPatternSource::vtkLithologyPatternSource()
{
  this->SetNumberOfInputPorts(0);
}

void vtkLithologyPatternSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Pattern: " << this->Pattern << "\n";
  os << indent << "Color: " << this->Color[0] << " " << this->Color[1] << " " << this->Color[2] << "\n";
  os << indent << "Size: " << this->Size << "\n";
}

int vtkLithologyPatternSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, this->Size - 1, 0, this->Size - 1, 0, 0 };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_UNSIGNED_CHAR, 3);
  return 1;
}

int vtkLithologyPatternSource::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  this->LastError.clear();
  geosketch::PatternImage tile;
  try
  {
    tile = geosketch::lithologyPattern(
      this->Pattern, { this->Color[0], this->Color[1], this->Color[2] }, this->Size);
  }
  catch (const std::invalid_argument& e)
  {
    this->LastError = e.what();
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  output->SetDimensions(tile.size, tile.size, 1);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("Pattern");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(static_cast<vtkIdType>(tile.size) * tile.size);
  std::copy(tile.rgb.begin(), tile.rgb.end(), rgb->GetPointer(0));
  output->GetPointData()->SetScalars(rgb);
  return 1;
}
