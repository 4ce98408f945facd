#include "vtkMapInterpretation.h"

#include "MapInterpretation.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseKey.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkMapInterpretation);
vtkInformationKeyMacro(vtkMapInterpretation, INTERPRETATION, ObjectBase);

vtkMapInterpretation* vtkMapInterpretation::GetFrom(vtkDataObject* data)
{
  return data ? vtkMapInterpretation::SafeDownCast(data->GetInformation()->Get(INTERPRETATION())) : nullptr;
}

void vtkMapInterpretation::SetOn(vtkDataObject* data, vtkMapInterpretation* interpretation)
{
  if (!data)
    return;
  if (interpretation)
    data->GetInformation()->Set(INTERPRETATION(), interpretation);
  else
    data->GetInformation()->Remove(INTERPRETATION());
}

int vtkMapInterpretation::GetNumberOfStrokes()
{
  return this->Interpretation ? static_cast<int>(this->Interpretation->strokes.size()) : 0;
}

int vtkMapInterpretation::GetNumberOfSeries()
{
  return this->Interpretation ? static_cast<int>(this->Interpretation->series.size()) : 0;
}

int vtkMapInterpretation::GetNumberOfRejectedStrokes()
{
  int n = 0;
  if (this->Interpretation)
    for (const auto& s : this->Interpretation->strokes)
      n += !s.accepted;
  return n;
}

void vtkMapInterpretation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Strokes: " << this->GetNumberOfStrokes() << "\n";
  os << indent << "Series: " << this->GetNumberOfSeries() << "\n";
}
