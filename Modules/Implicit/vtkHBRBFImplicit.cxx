#include "vtkHBRBFImplicit.h"

#include "Hbrbf.h"

#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

vtkStandardNewMacro(vtkHBRBFImplicit);

vtkHBRBFImplicit::vtkHBRBFImplicit() = default;
vtkHBRBFImplicit::~vtkHBRBFImplicit() = default;

void vtkHBRBFImplicit::SetValuePoints(vtkPoints* points)
{
  this->ValuePoints = points;
  this->Modified();
}

void vtkHBRBFImplicit::SetValues(vtkDataArray* values)
{
  this->Values = values;
  this->Modified();
}

void vtkHBRBFImplicit::SetGradientPoints(vtkPoints* points)
{
  this->GradientPoints = points;
  this->Modified();
}

void vtkHBRBFImplicit::SetGradients(vtkDataArray* gradients)
{
  this->Gradients = gradients;
  this->Modified();
}

void vtkHBRBFImplicit::SetInterpolant(std::shared_ptr<const geosketch::Hbrbf> interpolant)
{
  std::atomic_store(&this->Solved, std::move(interpolant));
  this->LastError.clear();
  this->Modified();
  this->SolveTime = this->GetMTime();
}

bool vtkHBRBFImplicit::Solve()
{
  this->LastError.clear();
  std::vector<geosketch::ValueConstraint> values;
  std::vector<geosketch::GradientConstraint> gradients;
  geosketch::Box3 box{ geosketch::Point3::Constant(std::numeric_limits<double>::max()),
    geosketch::Point3::Constant(std::numeric_limits<double>::lowest()) };
  auto grow = [&](const geosketch::Point3& p)
  {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  };
  try
  {
    if (this->ValuePoints)
    {
      const vtkIdType n = this->ValuePoints->GetNumberOfPoints();
      if (!this->Values || this->Values->GetNumberOfTuples() != n)
        throw std::invalid_argument("need one value per value point");
      for (vtkIdType i = 0; i < n; ++i)
      {
        double p[3];
        this->ValuePoints->GetPoint(i, p);
        values.push_back({ geosketch::Point3(p[0], p[1], p[2]), this->Values->GetComponent(i, 0) });
        grow(values.back().position);
      }
    }
    if (this->GradientPoints)
    {
      const vtkIdType m = this->GradientPoints->GetNumberOfPoints();
      if (!this->Gradients || this->Gradients->GetNumberOfTuples() != m ||
        this->Gradients->GetNumberOfComponents() != 3)
        throw std::invalid_argument("need one 3-component gradient per gradient point");
      for (vtkIdType j = 0; j < m; ++j)
      {
        double p[3], g[3];
        this->GradientPoints->GetPoint(j, p);
        this->Gradients->GetTuple(j, g);
        gradients.push_back({ geosketch::Point3(p[0], p[1], p[2]), Eigen::Vector3d(g[0], g[1], g[2]) });
        grow(gradients.back().position);
      }
    }
    const double* b = this->ModelBounds;
    if (b[0] < b[1] && b[2] < b[3] && b[4] < b[5])
      box = { geosketch::Point3(b[0], b[2], b[4]), geosketch::Point3(b[1], b[3], b[5]) };
    geosketch::HbrbfReport report;
    std::atomic_store(&this->Solved, std::shared_ptr<const geosketch::Hbrbf>(std::make_shared<geosketch::Hbrbf>(
      geosketch::Hbrbf::solve(values, gradients, box, 1e-9, &report))));
    this->MaxValueResidual = report.maxValueResidual;
    this->MaxGradientResidual = report.maxGradientResidual;
    this->ReciprocalCondition = report.reciprocalCondition;
  }
  catch (const std::exception& e)
  {
    this->LastError = e.what();
    std::atomic_store(&this->Solved, std::shared_ptr<const geosketch::Hbrbf>(std::make_shared<geosketch::Hbrbf>()));
    vtkErrorMacro(<< "cannot solve the HBRBF system: " << this->LastError);
    this->SolveTime = this->GetMTime();
    return false;
  }
  this->SolveTime = this->GetMTime();
  return true;
}

std::shared_ptr<const geosketch::Hbrbf> vtkHBRBFImplicit::Interpolant()
{
  // Evaluations may come from several threads: the interpolant is read and
  // replaced atomically, and solved once under the lock.
  std::shared_ptr<const geosketch::Hbrbf> current = std::atomic_load(&this->Solved);
  if (!current || this->SolveTime < this->GetMTime())
  {
    const std::lock_guard<std::mutex> lock(this->SolveMutex);
    current = std::atomic_load(&this->Solved);
    if (!current || this->SolveTime < this->GetMTime())
    {
      this->Solve();
      current = std::atomic_load(&this->Solved);
    }
  }
  return current;
}

double vtkHBRBFImplicit::EvaluateFunction(double x[3])
{
  return this->Interpolant()->value(geosketch::Point3(x[0], x[1], x[2]));
}

void vtkHBRBFImplicit::EvaluateGradient(double x[3], double g[3])
{
  const Eigen::Vector3d gradient = this->Interpolant()->gradient(geosketch::Point3(x[0], x[1], x[2]));
  g[0] = gradient.x();
  g[1] = gradient.y();
  g[2] = gradient.z();
}

void vtkHBRBFImplicit::FunctionValue(vtkDataArray* input, vtkDataArray* output)
{
  if (this->Transform || !input || input->GetNumberOfComponents() != 3)
  {
    // The transformed path point by point, as vtkImplicitFunction does.
    this->Superclass::FunctionValue(input, output);
    return;
  }
  const auto interpolant = this->Interpolant();
  const geosketch::Hbrbf& f = *interpolant;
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
        *o++ = f.value(geosketch::Point3(tuple[0], tuple[1], tuple[2]));
    });
}

void vtkHBRBFImplicit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ValuePoints: " << (this->ValuePoints ? this->ValuePoints->GetNumberOfPoints() : 0) << "\n";
  os << indent << "GradientPoints: " << (this->GradientPoints ? this->GradientPoints->GetNumberOfPoints() : 0)
     << "\n";
  os << indent << "ModelBounds: " << this->ModelBounds[0] << " " << this->ModelBounds[1] << " "
     << this->ModelBounds[2] << " " << this->ModelBounds[3] << " " << this->ModelBounds[4] << " "
     << this->ModelBounds[5] << "\n";
  os << indent << "MaxValueResidual: " << this->MaxValueResidual << "\n";
  os << indent << "ReciprocalCondition: " << this->ReciprocalCondition << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
