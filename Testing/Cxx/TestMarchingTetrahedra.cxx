// vtkMarchingTetrahedra in a pipeline: a sampled sphere gives a closed,
// 2-manifold, consistently oriented surface (no boundary or non-manifold
// edges; vtkMassProperties finds the sphere's volume), the same surface as
// vtkFlyingEdges3D within sampling, and normals toward higher values. Float
// points by default, double on request (the same surface), and float input
// scalars.
#include "vtkMarchingTetrahedra.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkMassProperties.h"
#include "vtkNew.h"

#include "OpenEdges.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSampleFunction.h"
#include "vtkSphere.h"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace
{
int check(bool ok, const std::string& what)
{
  if (!ok)
    std::cerr << "FAILED: " << what << "\n";
  return ok ? 0 : 1;
}

bool closedAndManifold(vtkPolyData* surface)
{
  return openEdges(surface) == 0;
}
}

int TestMarchingTetrahedra(int, char*[])
{
  int failures = 0;
  vtkNew<vtkSphere> sphere;
  sphere->SetRadius(0.8);
  vtkNew<vtkSampleFunction> sample;
  sample->SetImplicitFunction(sphere);
  sample->SetModelBounds(-1, 1, -1, 1, -1, 1);
  sample->SetSampleDimensions(48, 44, 40);
  sample->ComputeNormalsOff();
  vtkNew<vtkMarchingTetrahedra> tets;
  tets->SetInputConnection(sample->GetOutputPort());
  tets->SetValue(0.0);
  tets->ComputeNormalsOn();
  tets->Update();
  vtkPolyData* surface = tets->GetOutput();
  failures += check(surface->GetNumberOfCells() > 1000, "a surface");
  failures += check(surface->GetPoints()->GetDataType() == VTK_FLOAT, "float points by default");

  failures += check(closedAndManifold(surface), "closed and 2-manifold");

  // Consistent orientation: vtkPolyDataNormals with consistency on flips nothing.
  vtkNew<vtkPolyDataNormals> consistent;
  consistent->SetInputData(surface);
  consistent->ConsistencyOn();
  consistent->AutoOrientNormalsOff();
  consistent->SplittingOff();
  consistent->ComputeCellNormalsOn();
  consistent->Update();
  vtkDataArray* cellNormals = consistent->GetOutput()->GetCellData()->GetNormals();
  int agree = 0;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    double p[3][3];
    vtkIdType npts;
    const vtkIdType* ids;
    surface->GetCellPoints(c, npts, ids);
    for (int k = 0; k < 3; ++k)
      surface->GetPoint(ids[k], p[k]);
    const double u[3] = { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] };
    const double v[3] = { p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2] };
    const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
    const double* m = cellNormals->GetTuple3(c);
    agree += n[0] * m[0] + n[1] * m[1] + n[2] * m[2] > 0;
  }
  failures += check(agree == surface->GetNumberOfCells() || agree == 0, "orientation consistent over the surface");

  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(surface);
  mass->Update();
  const double exact = 4.0 / 3.0 * M_PI * 0.8 * 0.8 * 0.8;
  failures += check(std::abs(mass->GetVolume() - exact) < 0.02 * exact, "the sphere's volume");

  vtkNew<vtkFlyingEdges3D> flying;
  flying->SetInputConnection(sample->GetOutputPort());
  flying->SetValue(0, 0.0);
  flying->Update();
  vtkNew<vtkMassProperties> flyingMass;
  flyingMass->SetInputConnection(flying->GetOutputPort());
  flyingMass->Update();
  failures += check(std::abs(mass->GetSurfaceArea() - flyingMass->GetSurfaceArea()) < 0.02 * flyingMass->GetSurfaceArea(),
    "the same area as vtkFlyingEdges3D");

  // vtkSphere grows outward: the normals point away from the centre.
  vtkDataArray* normals = surface->GetPointData()->GetNormals();
  failures += check(normals != nullptr, "normals");
  if (normals)
  {
    int outward = 0;
    for (vtkIdType p = 0; p < surface->GetNumberOfPoints(); ++p)
    {
      double x[3];
      surface->GetPoint(p, x);
      const double* n = normals->GetTuple3(p);
      outward += (x[0] * n[0] + x[1] * n[1] + x[2] * n[2]) / 0.8 > 0.99;
    }
    failures += check(outward == surface->GetNumberOfPoints(), "normals along the gradient");
  }

  // Double points: the same surface, the points within float rounding.
  vtkNew<vtkMarchingTetrahedra> precise;
  precise->SetInputConnection(sample->GetOutputPort());
  precise->SetValue(0.0);
  precise->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  precise->Update();
  vtkPolyData* exact64 = precise->GetOutput();
  failures += check(exact64->GetPoints()->GetDataType() == VTK_DOUBLE, "double points on request");
  failures += check(exact64->GetNumberOfPoints() == surface->GetNumberOfPoints() &&
      exact64->GetNumberOfCells() == surface->GetNumberOfCells(),
    "double points: as many points and triangles");
  double worst = 0;
  for (vtkIdType p = 0; p < std::min(exact64->GetNumberOfPoints(), surface->GetNumberOfPoints()); ++p)
  {
    double a[3], b[3];
    exact64->GetPoint(p, a);
    surface->GetPoint(p, b);
    for (int k = 0; k < 3; ++k)
      worst = std::max(worst, std::abs(a[k] - b[k]));
  }
  failures += check(worst < 1e-6, "double points: the float points unrounded");
  failures += check(closedAndManifold(exact64), "double points: closed and 2-manifold");

  // Float scalars are read through the array dispatch.
  vtkNew<vtkSampleFunction> sampleFloat;
  sampleFloat->SetImplicitFunction(sphere);
  sampleFloat->SetModelBounds(-1, 1, -1, 1, -1, 1);
  sampleFloat->SetSampleDimensions(48, 44, 40);
  sampleFloat->ComputeNormalsOff();
  sampleFloat->SetOutputScalarTypeToFloat();
  vtkNew<vtkMarchingTetrahedra> fromFloat;
  fromFloat->SetInputConnection(sampleFloat->GetOutputPort());
  fromFloat->SetValue(0.0);
  fromFloat->Update();
  failures += check(closedAndManifold(fromFloat->GetOutput()), "float scalars: closed and 2-manifold");
  vtkNew<vtkMassProperties> floatMass;
  floatMass->SetInputConnection(fromFloat->GetOutputPort());
  floatMass->Update();
  failures += check(std::abs(floatMass->GetVolume() - exact) < 0.02 * exact, "float scalars: the sphere's volume");

  // Re-running refills the arrays of the last output only when nothing else
  // holds them: a shallow copy of the output keeps its surface.
  vtkNew<vtkPolyData> held;
  held->ShallowCopy(exact64);
  vtkNew<vtkPolyData> snapshot;
  snapshot->DeepCopy(exact64);
  precise->SetValue(0.3);
  precise->Update();
  failures += check(precise->GetOutput()->GetNumberOfPoints() != snapshot->GetNumberOfPoints(), "another iso-value");
  bool kept = held->GetNumberOfPoints() == snapshot->GetNumberOfPoints() &&
    held->GetNumberOfCells() == snapshot->GetNumberOfCells();
  for (vtkIdType p = 0; kept && p < held->GetNumberOfPoints(); ++p)
  {
    double a[3], b[3];
    held->GetPoint(p, a);
    snapshot->GetPoint(p, b);
    kept = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
  }
  for (vtkIdType c = 0; kept && c < held->GetNumberOfCells(); ++c)
  {
    vtkIdType na, nb;
    const vtkIdType *ia, *ib;
    held->GetCellPoints(c, na, ia);
    snapshot->GetCellPoints(c, nb, ib);
    kept = na == nb && std::equal(ia, ia + na, ib);
  }
  failures += check(kept, "a held output keeps its surface when the filter runs again");
  // Back at 0 (refilling the unheld arrays of the 0.3 run): the first surface.
  held->Initialize();
  precise->SetValue(0.0);
  precise->Update();
  vtkPolyData* again = precise->GetOutput();
  bool same = again->GetNumberOfPoints() == snapshot->GetNumberOfPoints() &&
    again->GetNumberOfCells() == snapshot->GetNumberOfCells();
  for (vtkIdType p = 0; same && p < again->GetNumberOfPoints(); ++p)
  {
    double a[3], b[3];
    again->GetPoint(p, a);
    snapshot->GetPoint(p, b);
    same = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
  }
  for (vtkIdType c = 0; same && c < again->GetNumberOfCells(); ++c)
  {
    vtkIdType na, nb;
    const vtkIdType *ia, *ib;
    again->GetCellPoints(c, na, ia);
    snapshot->GetCellPoints(c, nb, ib);
    same = na == nb && std::equal(ia, ia + na, ib);
  }
  failures += check(same, "running again gives the same surface");
  failures += check(closedAndManifold(again), "running again: closed and 2-manifold");
  return failures == 0 ? 0 : 1;
}
