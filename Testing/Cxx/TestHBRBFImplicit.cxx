// vtkHBRBFImplicit in a pipeline: a planar dip given as contact points and
// one gradient drives vtkSampleFunction and vtkContourFilter; the contour is
// the plane. The parallel batch evaluation equals point-by-point evaluation.
#include "vtkHBRBFImplicit.h"

#include "vtkContourFilter.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSampleFunction.h"

#include <cmath>
#include <iostream>
#include <random>

namespace
{
int check(bool ok, const std::string& what)
{
  if (!ok)
    std::cerr << "FAILED: " << what << "\n";
  return ok ? 0 : 1;
}
}

int TestHBRBFImplicit(int, char*[])
{
  int failures = 0;
  // A bed dipping 30 degrees to the east (azimuth 90): normal n; f = n.x - 100.
  const double dip = 30.0 * M_PI / 180.0;
  const double n[3] = { std::sin(dip), 0.0, std::cos(dip) };
  vtkNew<vtkPoints> contacts;
  vtkNew<vtkDoubleArray> values;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1000.0);
  for (int i = 0; i < 12; ++i)
  {
    // Points on the plane n.x = 100 (solve for z).
    const double x = u(rng), y = u(rng);
    const double z = (100.0 - n[0] * x) / n[2];
    contacts->InsertNextPoint(x, y, z);
    values->InsertNextValue(0.0);
  }
  vtkNew<vtkPoints> dipPoints;
  dipPoints->InsertNextPoint(500, 500, -200);
  vtkNew<vtkDoubleArray> dipVectors;
  dipVectors->SetNumberOfComponents(3);
  dipVectors->InsertNextTuple(n);

  vtkNew<vtkHBRBFImplicit> f;
  f->SetValuePoints(contacts);
  f->SetValues(values);
  f->SetGradientPoints(dipPoints);
  f->SetGradients(dipVectors);
  f->SetModelBounds(0, 1000, 0, 1000, -1000, 0);
  failures += check(f->Solve(), "solve");
  failures += check(f->GetMaxValueResidual() < 1e-6 * 1000, "contacts honoured");

  double probe[3] = { 250, 400, -300 };
  // To 1e-6 of the box (the coplanar contacts make the system less well conditioned).
  failures += check(std::abs(f->EvaluateFunction(probe) - (n[0] * 250 + n[2] * -300 - 100)) < 1e-6 * 1000,
    "value is the signed distance to the plane");
  double g[3];
  f->EvaluateGradient(probe, g);
  failures += check(std::abs(g[0] - n[0]) + std::abs(g[1]) + std::abs(g[2] - n[2]) < 1e-6, "gradient");

  vtkNew<vtkSampleFunction> sample;
  sample->SetImplicitFunction(f);
  sample->SetModelBounds(0, 1000, 0, 1000, -1000, 0);
  sample->SetSampleDimensions(25, 25, 25);
  sample->ComputeNormalsOff();
  vtkNew<vtkContourFilter> contour;
  contour->SetInputConnection(sample->GetOutputPort());
  contour->SetValue(0, 0.0);
  contour->Update();
  vtkPolyData* surface = contour->GetOutput();
  failures += check(surface->GetNumberOfPoints() > 100, "a contour surface");
  double worst = 0.0;
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    worst = std::max(worst, std::abs(n[0] * p[0] + n[1] * p[1] + n[2] * p[2] - 100.0));
  }
  failures += check(worst < 1e-3, "the contour lies on the plane");

  // Batch evaluation (vtkSMPTools) against single points.
  vtkNew<vtkDoubleArray> in, out;
  in->SetNumberOfComponents(3);
  for (int i = 0; i < 1000; ++i)
    in->InsertNextTuple3(u(rng), u(rng), -u(rng));
  f->FunctionValue(in, out);
  double difference = 0.0;
  for (vtkIdType i = 0; i < in->GetNumberOfTuples(); ++i)
  {
    double p[3];
    in->GetTuple(i, p);
    difference = std::max(difference, std::abs(out->GetValue(i) - f->EvaluateFunction(p)));
  }
  failures += check(out->GetNumberOfTuples() == 1000 && difference == 0.0, "batch = single");

  // No constraints: an error, and the function is 0.
  vtkNew<vtkHBRBFImplicit> empty;
  empty->GlobalWarningDisplayOff();
  failures += check(!empty->Solve(), "nothing to solve");
  failures += check(std::string(empty->GetLastError()).find("no constraints") != std::string::npos,
    "the reason is given");
  failures += check(empty->EvaluateFunction(probe) == 0.0, "zero function after a failed solve");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
