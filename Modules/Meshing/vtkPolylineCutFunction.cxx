#include "vtkPolylineCutFunction.h"

#include "PolylineCut.h"

#include "vtkObjectFactory.h"
#include "vtkPoints.h"

#include <algorithm>
#include <stdexcept>

vtkStandardNewMacro(vtkPolylineCutFunction);

vtkPolylineCutFunction::vtkPolylineCutFunction() = default;
vtkPolylineCutFunction::~vtkPolylineCutFunction() = default;

void vtkPolylineCutFunction::SetPoints(vtkPoints* points)
{
  if (this->Points == points)
    return;
  this->Points = points;
  this->Modified();
}

vtkPoints* vtkPolylineCutFunction::GetPoints()
{
  return this->Points;
}

vtkMTimeType vtkPolylineCutFunction::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Points)
    t = std::max(t, this->Points->GetMTime());
  return t;
}

std::shared_ptr<const geosketch::PolylineCut> vtkPolylineCutFunction::Cut()
{
  // Evaluations may come from several threads: the cut is read and replaced
  // atomically and rebuilt once under the lock.
  const vtkMTimeType now = this->GetMTime();
  if (this->BuildTime.load() >= now)
    return std::atomic_load(&this->Built);
  const std::lock_guard<std::mutex> lock(this->BuildMutex);
  if (this->BuildTime.load() >= now)
    return std::atomic_load(&this->Built);
  std::shared_ptr<const geosketch::PolylineCut> cut;
  try
  {
    geosketch::Polyline2 line;
    const vtkIdType n = this->Points ? this->Points->GetNumberOfPoints() : 0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3];
      this->Points->GetPoint(i, p);
      line.emplace_back(p[0], p[1]);
    }
    cut = std::make_shared<const geosketch::PolylineCut>(line);
    this->LastError.clear();
  }
  catch (const std::invalid_argument& e)
  {
    this->LastError = e.what();
    vtkErrorMacro(<< "the polyline cannot be used: " << this->LastError);
  }
  std::atomic_store(&this->Built, cut);
  this->BuildTime = now;
  return cut;
}

double vtkPolylineCutFunction::EvaluateFunction(double x[3])
{
  const auto cut = this->Cut();
  return cut ? cut->value(geosketch::Point3(x[0], x[1], x[2])) : 0.0;
}

void vtkPolylineCutFunction::EvaluateGradient(double x[3], double g[3])
{
  const auto cut = this->Cut();
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
  if (cut)
    cut->value(geosketch::Point3(x[0], x[1], x[2]), &gradient);
  g[0] = gradient.x();
  g[1] = gradient.y();
  g[2] = gradient.z();
}

const char* vtkPolylineCutFunction::GetLastError()
{
  this->Cut();
  return this->LastError.c_str();
}

bool vtkPolylineCutFunction::GetSelfIntersecting()
{
  const auto cut = this->Cut();
  return cut && cut->selfIntersecting();
}

void vtkPolylineCutFunction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Points: " << (this->Points ? this->Points->GetNumberOfPoints() : 0) << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
