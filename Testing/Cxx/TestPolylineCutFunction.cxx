// vtkPolylineCutFunction in pipelines: clipping a block (the kept volume
// against the area left of the line, exact for a straight line), a contour
// of the sampled function on the line itself, modification times and a
// polyline that cannot be used.
#include "vtkPolylineCutFunction.h"

#include "vtkContourFilter.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSampleFunction.h"
#include "vtkTableBasedClipDataSet.h"
#include "vtkTetra.h"
#include "vtkUnstructuredGrid.h"

#include <array>
#include <cmath>
#include <initializer_list>
#include <iostream>
#include <sstream>

namespace
{
bool check(bool condition, const std::string& what)
{
  if (!condition)
    std::cerr << "FAILED: " << what << "\n";
  return condition;
}

vtkSmartPointer<vtkPolylineCutFunction> cutThrough(std::initializer_list<std::array<double, 2>> xy)
{
  vtkNew<vtkPoints> points;
  for (const auto& p : xy)
    points->InsertNextPoint(p[0], p[1], 123.0); // z plays no part
  auto cut = vtkSmartPointer<vtkPolylineCutFunction>::New();
  cut->SetPoints(points);
  return cut;
}

/// The block [x0, x1] x [y0, y1] x [z0, z1] on a grid of this spacing, clipped
/// to the left of the cut (the part a cut keeps): its volume and bounds.
double keptVolume(vtkPolylineCutFunction* cut, const double box[6], double spacing, double bounds[6])
{
  vtkNew<vtkImageData> block;
  block->SetOrigin(box[0], box[2], box[4]);
  block->SetSpacing(spacing, spacing, spacing);
  block->SetDimensions(static_cast<int>(std::lround((box[1] - box[0]) / spacing)) + 1,
    static_cast<int>(std::lround((box[3] - box[2]) / spacing)) + 1,
    static_cast<int>(std::lround((box[5] - box[4]) / spacing)) + 1);
  vtkNew<vtkTableBasedClipDataSet> clip;
  clip->SetInputData(block);
  clip->SetClipFunction(cut);
  clip->InsideOutOn(); // keep the negative side
  clip->Update();
  vtkUnstructuredGrid* kept = clip->GetOutput();
  kept->GetBounds(bounds);
  // The volume: every cell cut into tetrahedra.
  double volume = 0;
  vtkNew<vtkGenericCell> cell;
  vtkNew<vtkIdList> ids;
  vtkNew<vtkPoints> corners;
  for (vtkIdType c = 0; c < kept->GetNumberOfCells(); ++c)
  {
    kept->GetCell(c, cell);
    cell->Triangulate(0, ids, corners);
    for (vtkIdType t = 0; t + 3 < corners->GetNumberOfPoints(); t += 4)
    {
      double p[4][3];
      for (int k = 0; k < 4; ++k)
        corners->GetPoint(t + k, p[k]);
      volume += std::abs(vtkTetra::ComputeVolume(p[0], p[1], p[2], p[3]));
    }
  }
  return volume;
}
} // namespace

int TestPolylineCutFunction(int, char*[])
{
  bool ok = true;

  // A straight diagonal line: the signed distance is linear, so the clip is
  // exact: the triangle above the diagonal of a 10 x 10 block, 5 high.
  {
    auto cut = cutThrough({ { { 0, 0 } }, { { 10, 10 } } });
    double x[3] = { 10, 0, 7 }, g[3];
    ok &= check(std::abs(cut->EvaluateFunction(x) - std::sqrt(50.0)) < 1e-12, "right of the diagonal is positive");
    cut->EvaluateGradient(x, g);
    ok &= check(std::abs(g[0] - std::sqrt(0.5)) < 1e-12 && std::abs(g[1] + std::sqrt(0.5)) < 1e-12 && g[2] == 0,
      "the gradient is the horizontal right-hand normal");
    const double box[6] = { 0, 10, 0, 10, 0, 5 };
    double bounds[6];
    const double volume = keptVolume(cut, box, 0.5, bounds);
    ok &= check(std::abs(volume - 250.0) < 1e-6, "kept volume " + std::to_string(volume) + ", expected 250");
  }

  // An L (east, then north) through a block: kept is x < 10, y > 0 of
  // [2, 16] x [-6, 8] x [0, 3], that is 8 x 8 x 3 = 192. The rounded corner of
  // the distance on the removed side costs a little near the corner only.
  {
    auto cut = cutThrough({ { { 0, 0 } }, { { 10, 0 } }, { { 10, 10 } } });
    const double box[6] = { 2, 16, -6, 8, 0, 3 };
    double bounds[6];
    const double volume = keptVolume(cut, box, 0.25, bounds);
    ok &= check(std::abs(volume - 192.0) < 0.01 * 192.0, "L: kept volume " + std::to_string(volume) + ", expected 192");
    ok &= check(std::abs(bounds[0] - 2) < 1e-9 && std::abs(bounds[1] - 10) < 1e-6 && std::abs(bounds[2]) < 1e-6 &&
        std::abs(bounds[3] - 8) < 1e-9,
      "L: the kept part is [2, 10] x [0, 8]");
  }

  // The zero contour of the sampled V lies on its arms and their rays
  // (2x + y = 10 for x < 5, 2x - y = 10 for x > 5), from one side of the
  // box to the other.
  {
    auto cut = cutThrough({ { { 0, 10 } }, { { 5, 0 } }, { { 10, 10 } } });
    vtkNew<vtkSampleFunction> sample;
    sample->SetImplicitFunction(cut);
    sample->SetModelBounds(-5, 15, -5, 25, 0, 1);
    sample->SetSampleDimensions(101, 151, 3);
    sample->ComputeNormalsOff();
    vtkNew<vtkContourFilter> contour;
    contour->SetInputConnection(sample->GetOutputPort());
    contour->SetValue(0, 0.0);
    contour->Update();
    vtkPolyData* surface = contour->GetOutput();
    ok &= check(surface->GetNumberOfPoints() > 100, "the V's contour has points");
    double worst = 0;
    for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
    {
      double p[3];
      surface->GetPoint(i, p);
      const double arm = p[0] < 5 ? 2 * p[0] + p[1] - 10 : 2 * p[0] - p[1] - 10;
      worst = std::max(worst, std::abs(arm) / std::sqrt(5.0));
    }
    ok &= check(worst < 0.05, "contour points off the V by up to " + std::to_string(worst));
    double b[6];
    surface->GetBounds(b);
    ok &= check(b[0] < -4.9 && b[1] > 14.9 && b[3] > 19.9 && b[2] > -0.2 && b[2] < 0.2,
      "the contour runs along both rays across the box, down to the tip: x " + std::to_string(b[0]) + " to " +
        std::to_string(b[1]) + ", y " + std::to_string(b[2]) + " to " + std::to_string(b[3]));
  }

  // Modification time: moving a point changes the function.
  {
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(10, 0, 0);
    vtkNew<vtkPolylineCutFunction> cut;
    cut->SetPoints(points);
    double x[3] = { 5, -3, 0 };
    ok &= check(std::abs(cut->EvaluateFunction(x) - 3) < 1e-12, "straight line before the move");
    const vtkMTimeType before = cut->GetMTime();
    points->SetPoint(1, 0, 10, 0); // now the line runs north along x = 0
    points->Modified();
    ok &= check(cut->GetMTime() > before, "the points' change shows in GetMTime");
    ok &= check(std::abs(cut->EvaluateFunction(x) - 5) < 1e-12, "the moved line is used");
    ok &= check(!cut->GetSelfIntersecting() && *cut->GetLastError() == 0, "a good line has no error");
    std::ostringstream print;
    cut->Print(print);
    ok &= check(print.str().find("Points: 2") != std::string::npos, "PrintSelf shows the points");
  }

  // Fewer than two distinct points: an error, and the function is 0.
  {
    auto cut = cutThrough({ { { 3, 3 } }, { { 3, 3 } } });
    const int display = vtkObject::GetGlobalWarningDisplay();
    vtkObject::GlobalWarningDisplayOff();
    double x[3] = { 1, 2, 3 };
    const double v = cut->EvaluateFunction(x);
    vtkObject::SetGlobalWarningDisplay(display);
    ok &= check(v == 0.0, "an unusable line gives 0");
    ok &= check(std::string(cut->GetLastError()).find("two distinct points") != std::string::npos,
      "the error says why: " + std::string(cut->GetLastError()));
  }
  return ok ? 0 : 1;
}
