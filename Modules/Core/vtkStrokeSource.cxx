#include "vtkStrokeSource.h"

#include "DocumentError.h"
#include "DocumentFormat.h"
#include "MapDocumentIO.h"

#include "StrokePolyData.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkStrokeSource);

int vtkStrokeSource::CanReadFile(const char* fileName)
{
  return fileName && geosketch::isMapFormat(geosketch::documentFormatOf(fileName)) ? 1 : 0;
}

vtkStrokeSource::vtkStrokeSource()
{
  this->SetNumberOfInputPorts(0);
}

vtkStrokeSource::~vtkStrokeSource()
{
  this->SetFileName(nullptr);
}

int vtkStrokeSource::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->LastError.clear();
  const std::string name = this->FileName && *this->FileName ? this->FileName : "(document text)";
  if (this->DocumentText.empty() && !(this->FileName && *this->FileName))
  {
    this->LastError = "no FileName";
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  try
  {
    const geosketch::MapDocument doc = this->DocumentText.empty() ? geosketch::readMapDocument(this->FileName)
                                                                  : geosketch::parseMapDocument(this->DocumentText, name);
    geosketch::mapDocumentToPolyData(doc, output);
  }
  catch (const geosketch::DocumentError& e)
  {
    this->LastError = e.what();
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  return 1;
}

void vtkStrokeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "DocumentText: " << (this->DocumentText.empty() ? "(none)" : "(set)") << "\n";
}
