#include "vtkSectionStrokeSource.h"

#include "DocumentError.h"
#include "DocumentFormat.h"
#include "SectionStrokePolyData.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <exception>

vtkStandardNewMacro(vtkSectionStrokeSource);

int vtkSectionStrokeSource::CanReadFile(const char* fileName)
{
  return fileName && geosketch::isSectionFormat(geosketch::documentFormatOf(fileName)) ? 1 : 0;
}

vtkSectionStrokeSource::vtkSectionStrokeSource()
{
  this->SetNumberOfInputPorts(0);
}

vtkSectionStrokeSource::~vtkSectionStrokeSource()
{
  this->SetFileName(nullptr);
}

int vtkSectionStrokeSource::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->LastError.clear();
  const std::string name = this->FileName && *this->FileName ? this->FileName : "(document text)";
  try
  {
    if (this->DocumentText.empty() && !(this->FileName && *this->FileName))
      throw std::runtime_error("no FileName");
    const geosketch::SectionDocument doc = this->DocumentText.empty()
      ? geosketch::readSectionDocument(this->FileName)
      : geosketch::parseSectionDocument(this->DocumentText, name);
    geosketch::sectionDocumentToPolyData(doc, output);
  }
  catch (const std::exception& e)
  {
    this->LastError = e.what();
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  return 1;
}

void vtkSectionStrokeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "DocumentText: " << (this->DocumentText.empty() ? "(none)" : "(set)") << "\n";
}
