#include "vtkGeologicFieldImplicit.h"

#include "GeologicModel.h"
#include "MapModeller.h"
#include "vtkSampledModel.h"

#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDataObject.h"
#include "vtkObjectFactory.h"
#include "vtkSMPTools.h"

#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkGeologicFieldImplicit);

struct vtkGeologicFieldImplicit::State
{
  std::shared_ptr<const geosketch::GeologicModel> Model = std::make_shared<const geosketch::GeologicModel>();
  int SeriesIndex = -1; // into the interpretation; -1: evaluate nothing (0)
  int FaultStructure = -1;
  std::vector<std::string> Rocks;
  std::vector<double> Surfaces;
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 };
};

vtkGeologicFieldImplicit::vtkGeologicFieldImplicit() = default;
vtkGeologicFieldImplicit::~vtkGeologicFieldImplicit() = default;

void vtkGeologicFieldImplicit::SetModelData(vtkDataObject* data)
{
  if (this->ModelData != data)
  {
    this->ModelData = data;
    this->Modified();
  }
}

vtkDataObject* vtkGeologicFieldImplicit::GetModelData()
{
  return this->ModelData;
}

vtkMTimeType vtkGeologicFieldImplicit::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->ModelData)
    t = std::max(t, this->ModelData->GetMTime());
  return t;
}

void vtkGeologicFieldImplicit::SetSeries(int s)
{
  if (this->Series != s || this->Fault != -1)
  {
    this->Series = s;
    this->Fault = -1;
    this->Modified();
  }
}

void vtkGeologicFieldImplicit::SetFault(int k)
{
  if (this->Fault != k)
  {
    this->Fault = k;
    this->Modified();
  }
}

bool vtkGeologicFieldImplicit::Update()
{
  auto state = std::make_shared<State>();
  this->LastError.clear();
  try
  {
    vtkSampledModel* carried = vtkSampledModel::GetFrom(this->ModelData);
    if (!carried || !carried->Model)
      throw std::runtime_error(this->ModelData ? "the model data carries no geologic model (the output of a vtkGeologicModelFilter, updated)"
                                               : "no model data: SetModelData(the output of a vtkGeologicModelFilter)");
    const geosketch::GeologicModelReport& report = *carried->Model->report;
    const geosketch::MapInterpretation& in = *carried->Model->interpretation;
    state->Model = carried->Model->model;
    const auto& box = state->Model->box();
    const double b[6] = { box.min.x(), box.max.x(), box.min.y(), box.max.y(), box.min.z(), box.max.z() };
    std::copy(b, b + 6, state->Bounds);
    if (this->Fault >= 0)
    {
      bool found = false;
      for (const auto& f : report.faults)
        if (f.structure == this->Fault)
        {
          found = true;
          if (!f.built)
            throw std::runtime_error(f.message);
        }
      if (!found)
        throw std::runtime_error("structure " + std::to_string(this->Fault) + " is not a fault");
      state->FaultStructure = this->Fault;
    }
    else
    {
      for (std::size_t s = 0; s < in.series.size(); ++s)
        if (in.series[s].id == this->Series)
          state->SeriesIndex = static_cast<int>(s);
      if (state->SeriesIndex < 0)
        throw std::runtime_error("the map has no series " + std::to_string(this->Series));
      const auto& sr = report.series[static_cast<std::size_t>(state->SeriesIndex)];
      if (!sr.built)
      {
        state->SeriesIndex = -1;
        throw std::runtime_error(sr.message);
      }
      state->Rocks = sr.rocks;
      state->Surfaces = sr.surfaceValues;
    }
  }
  catch (const std::exception& e)
  {
    this->LastError = e.what();
    vtkErrorMacro(<< this->LastError);
    state->SeriesIndex = -1;
    state->FaultStructure = -1;
    std::atomic_store(&this->Current, std::shared_ptr<const State>(state));
    this->BuildTime = this->GetMTime();
    return false;
  }
  std::atomic_store(&this->Current, std::shared_ptr<const State>(state));
  this->BuildTime = this->GetMTime();
  return true;
}

std::shared_ptr<const vtkGeologicFieldImplicit::State> vtkGeologicFieldImplicit::Built()
{
  // Evaluations may come from several threads: the state is read and
  // replaced atomically, and built once under the lock.
  std::shared_ptr<const State> current = std::atomic_load(&this->Current);
  if (!current || this->BuildTime < this->GetMTime())
  {
    const std::lock_guard<std::mutex> lock(this->BuildMutex);
    current = std::atomic_load(&this->Current);
    if (!current || this->BuildTime < this->GetMTime())
    {
      this->Update();
      current = std::atomic_load(&this->Current);
    }
  }
  return current;
}

namespace
{
double evaluate(const geosketch::GeologicModel& model, int series, int fault, const geosketch::Point3& p)
{
  if (fault >= 0)
    return model.faultValue(fault, p);
  if (series >= 0)
    return model.seriesValue(series, p);
  return 0.0;
}
}

double vtkGeologicFieldImplicit::EvaluateFunction(double x[3])
{
  const auto s = this->Built();
  return evaluate(*s->Model, s->SeriesIndex, s->FaultStructure, geosketch::Point3(x[0], x[1], x[2]));
}

void vtkGeologicFieldImplicit::EvaluateGradient(double x[3], double g[3])
{
  const auto s = this->Built();
  const geosketch::Point3 p(x[0], x[1], x[2]);
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
  if (s->FaultStructure >= 0)
    gradient = s->Model->faultGradient(s->FaultStructure, p);
  else if (s->SeriesIndex >= 0)
    gradient = s->Model->seriesGradient(s->SeriesIndex, p);
  g[0] = gradient.x();
  g[1] = gradient.y();
  g[2] = gradient.z();
}

void vtkGeologicFieldImplicit::FunctionValue(vtkDataArray* input, vtkDataArray* output)
{
  if (this->Transform || !input || input->GetNumberOfComponents() != 3)
  {
    this->Superclass::FunctionValue(input, output);
    return;
  }
  const auto s = this->Built();
  const vtkIdType n = input->GetNumberOfTuples();
  output->SetNumberOfComponents(1);
  output->SetNumberOfTuples(n);
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      const auto in = vtk::DataArrayTupleRange<3>(input, begin, end);
      auto out = vtk::DataArrayValueRange<1>(output, begin, end);
      auto o = out.begin();
      for (const auto tuple : in)
        *o++ = evaluate(*s->Model, s->SeriesIndex, s->FaultStructure, geosketch::Point3(tuple[0], tuple[1], tuple[2]));
    });
}

int vtkGeologicFieldImplicit::GetNumberOfRocks()
{
  return static_cast<int>(this->Built()->Rocks.size());
}

const char* vtkGeologicFieldImplicit::GetRockName(int age)
{
  const auto s = this->Built(); // the names live as long as the state this object holds
  if (age < 0 || age >= static_cast<int>(s->Rocks.size()))
    return nullptr;
  return s->Rocks[static_cast<std::size_t>(age)].c_str();
}

double vtkGeologicFieldImplicit::GetSurfaceValue(int age)
{
  const auto s = this->Built();
  if (age < 0 || age >= static_cast<int>(s->Surfaces.size()))
    return std::numeric_limits<double>::quiet_NaN();
  return s->Surfaces[static_cast<std::size_t>(age)];
}

void vtkGeologicFieldImplicit::GetModelBounds(double bounds[6])
{
  const auto s = this->Built();
  std::copy(s->Bounds, s->Bounds + 6, bounds);
}

void vtkGeologicFieldImplicit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ModelData: " << this->ModelData.Get() << "\n";
  os << indent << "Series: " << this->Series << "\n";
  os << indent << "Fault: " << this->Fault << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
