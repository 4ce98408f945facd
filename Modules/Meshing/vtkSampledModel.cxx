#include "vtkSampledModel.h"

#include "MapModeller.h"
#include "ModelLegend.h"
#include "ModelSampler.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseKey.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkSampledModel);
vtkInformationKeyMacro(vtkSampledModel, MODEL, ObjectBase);

vtkSampledModel* vtkSampledModel::GetFrom(vtkDataObject* data)
{
  return data ? vtkSampledModel::SafeDownCast(data->GetInformation()->Get(MODEL())) : nullptr;
}

void vtkSampledModel::SetOn(vtkDataObject* data, vtkSampledModel* model)
{
  if (!data)
    return;
  if (model)
    data->GetInformation()->Set(MODEL(), model);
  else
    data->GetInformation()->Remove(MODEL());
}

int vtkSampledModel::GetNumberOfRocks()
{
  return this->Legend ? static_cast<int>(this->Legend->size()) : 0;
}

int vtkSampledModel::GetNumberOfSeries()
{
  return this->Model && this->Model->model ? static_cast<int>(this->Model->model->numberOfSeries()) : 0;
}

int vtkSampledModel::GetNumberOfFaultBlocks()
{
  return this->Samples && this->Samples->blocks ? static_cast<int>(this->Samples->blocks->blocks.size()) : 0;
}

const char* vtkSampledModel::GetRockName(int r)
{
  if (!this->Legend || r < 0 || r >= static_cast<int>(this->Legend->size()))
    return "";
  return (*this->Legend)[static_cast<std::size_t>(r)].name.c_str();
}

void vtkSampledModel::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Rocks: " << this->GetNumberOfRocks() << "\n";
  os << indent << "Series: " << this->GetNumberOfSeries() << "\n";
  os << indent << "FaultBlocks: " << this->GetNumberOfFaultBlocks() << "\n";
}
