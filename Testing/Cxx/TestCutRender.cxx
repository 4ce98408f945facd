// Image regression test: the Fig. 14 block model cut by a vertical plane
// (vtkSeriesCSG, vtkCutBlockScene: vtkExplodeRocks, vtkClipRocksWithPlane),
// the sections capped in the rocks' colours. Before the picture, the
// geometry: every cut rock is still closed (no holes), every cap is flat and
// lies in the plane, nothing is left on the removed side, and the caps
// together cover the plane's section of the model box.
#include "OpenEdges.h"
#include "TestArguments.h"
#include "vtkCutBlockScene.h"
#include "MapPipeline.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTriangle.h"

#include <cmath>
#include <iostream>

int TestCutRender(int argc, char* argv[])
{
  const TestArguments args(argc, argv);
  const std::string map = args.data + "/maps/fig14-complex.json";
  MapPipeline pipeline(map.c_str(), 80, 80, 30);
  vtkSeriesCSG* csg = pipeline.solids;
  csg->Update();
  vtkNew<vtkCutBlockScene> scene;
  scene->SetSolids(csg->GetOutput());
  scene->SetZScale(1.5);
  // A vertical plane through (500, 250) running east-south-east, from
  // (0, 395.8) to (1000, 104.2): 1000 / 0.96 long in the map, across the
  // anticline, both faults and the younger series (all eight rocks); the
  // model is 400 x 1.5 = 600 high. The part toward the south (and the iso
  // camera) is removed.
  const double origin[3] = { 500, 250, -300 }, normal[3] = { -0.28, -0.96, 0 };
  scene->SetCutPlane(origin, normal);
  scene->SetCutEnabled(true);
  vtkMultiBlockDataSet* rocks = scene->GetRocks();

  bool ok = true;
  double capArea = 0, worstOffPlane = 0, worstRemoved = -1e300;
  int cutRocks = 0;
  for (unsigned int b = 0; b < rocks->GetNumberOfBlocks(); ++b)
  {
    auto* rock = vtkPolyData::SafeDownCast(rocks->GetBlock(b));
    if (!rock || rock->GetNumberOfCells() == 0)
      continue;
    vtkDataArray* section = rock->GetCellData()->GetArray("section");
    if (!section)
    {
      std::cerr << "FAILED: block " << b << " has no cell data `section`\n";
      return 1;
    }
    for (vtkIdType p = 0; p < rock->GetNumberOfPoints(); ++p)
    {
      double x[3];
      rock->GetPoint(p, x);
      worstRemoved = std::max(worstRemoved,
        normal[0] * (x[0] - origin[0]) + normal[1] * (x[1] - origin[1]) + normal[2] * (x[2] - origin[2]));
    }
    bool capped = false;
    for (vtkIdType c = 0; c < rock->GetNumberOfCells(); ++c)
    {
      if (section->GetTuple1(c) == 0)
        continue;
      capped = true;
      vtkIdType count;
      const vtkIdType* ids;
      rock->GetCellPoints(c, count, ids);
      for (vtkIdType k = 0; k < count; ++k)
      {
        double x[3];
        rock->GetPoint(ids[k], x);
        worstOffPlane = std::max(worstOffPlane,
          std::abs(normal[0] * (x[0] - origin[0]) + normal[1] * (x[1] - origin[1]) + normal[2] * (x[2] - origin[2])));
      }
      for (vtkIdType k = 1; k + 1 < count; ++k) // a fan: the caps are convex or triangles
      {
        double p0[3], p1[3], p2[3];
        rock->GetPoint(ids[0], p0);
        rock->GetPoint(ids[k], p1);
        rock->GetPoint(ids[k + 1], p2);
        capArea += vtkTriangle::TriangleArea(p0, p1, p2);
      }
    }
    cutRocks += capped;
    // Closed: no edge used by one polygon only, none by more than two.
    if (const vtkIdType open = openEdges(rock))
    {
      std::cerr << "FAILED: cut rock " << b << " has " << open << " open or non-manifold edges\n";
      ok = false;
    }
  }
  const double expectedArea = 1000.0 / 0.96 * 600.0;
  std::cout << cutRocks << " rocks cut, cap area " << capArea << " of " << expectedArea << ", caps off the plane by "
            << worstOffPlane << ", removed side reached by " << worstRemoved << "\n";
  if (cutRocks < 8)
  {
    std::cerr << "FAILED: only " << cutRocks << " rocks have a section\n";
    ok = false;
  }
  if (worstOffPlane > 1e-6)
  {
    std::cerr << "FAILED: cap points lie off the plane by " << worstOffPlane << "\n";
    ok = false;
  }
  if (worstRemoved > 1e-6)
  {
    std::cerr << "FAILED: points remain on the removed side (" << worstRemoved << ")\n";
    ok = false;
  }
  // The solids fill 99% of the box at this resolution (solids.md): so do
  // their sections.
  if (std::abs(capArea - expectedArea) > 0.02 * expectedArea)
  {
    std::cerr << "FAILED: the caps cover " << capArea << ", the section of the box is " << expectedArea << "\n";
    ok = false;
  }

  vtkNew<vtkRenderer> renderer;
  scene->Populate(renderer);
  vtkNew<vtkRenderWindow> window;
  window->AddRenderer(renderer);
  window->SetSize(640, 420);
  window->SetMultiSamples(0);
  window->Render();
  const int result = vtkRegressionTestImage(window);
  return ok && result == vtkRegressionTester::PASSED ? 0 : 1;
}
