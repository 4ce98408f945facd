// Image regression test: the Fig. 14 block cut along the map's own `cut`
// stroke (a hand-drawn line across the anticline and the younger series,
// de-noised as contact strokes are), the part on its right removed: the
// section shows every rock it crosses in its colour. Before the picture, the
// geometry: every rock stays closed, and nothing is left on the removed side
// beyond 5% of the grid spacing (the section's points lie on the cut surface;
// a crease point that a fold keeps on its edge may sit slightly off it, the
// cut's distance being bent where the line bends).
#include "PolylineCut.h"
#include "MapDocumentIO.h"
#include "OpenEdges.h"
#include "TestArguments.h"
#include "vtkGeologicBlockScene.h"
#include "vtkPolylineCutFunction.h"
#include "MapPipeline.h"

#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <iostream>

int TestPolylineCutRender(int argc, char* argv[])
{
  const TestArguments args(argc, argv);
  const std::string map = args.data + "/maps/fig14-complex.json";
  const auto line = geosketch::documentCut(geosketch::readMapDocument(map), map);
  if (!line)
  {
    std::cerr << "FAILED: the Fig. 14 map has no cut stroke\n";
    return 1;
  }
  vtkNew<vtkPoints> points;
  for (const auto& p : line->points())
    points->InsertNextPoint(p.x(), p.y(), 0.0);
  vtkNew<vtkPolylineCutFunction> cut;
  cut->SetPoints(points);
  MapPipeline pipeline(map.c_str(), 100, 100, 36); // the default of `build`
  vtkSeriesCSG* csg = pipeline.solids;
  csg->SetCutFunction(cut);
  csg->Update();
  vtkMultiBlockDataSet* solids = csg->GetOutput();
  bool ok = solids->GetNumberOfBlocks() > 0;
  double worstRemoved = -1e300;
  int onSection = 0;
  const double spacing = 1000.0 / 99; // 100 nodes across the 1000 m map
  const double snap = 1e-3 * spacing;  // the marching-tetrahedra snap of an edge
  for (unsigned int b = 0; b < solids->GetNumberOfBlocks(); ++b)
  {
    auto* rock = vtkPolyData::SafeDownCast(solids->GetBlock(b));
    if (!rock)
      continue;
    if (const vtkIdType open = openEdges(rock))
    {
      std::cerr << "FAILED: rock " << b << " has " << open << " open edges\n";
      ok = false;
    }
    for (vtkIdType p = 0; p < rock->GetNumberOfPoints(); ++p)
    {
      double x[3];
      rock->GetPoint(p, x);
      const double d = line->value(geosketch::Point3(x[0], x[1], x[2]));
      worstRemoved = std::max(worstRemoved, d);
      onSection += std::abs(d) <= snap;
    }
  }
  std::cout << solids->GetNumberOfBlocks() << " rocks, " << onSection << " points on the section, removed side reached by "
            << worstRemoved << "\n";
  if (worstRemoved > 0.05 * spacing || onSection < 100)
  {
    std::cerr << "FAILED: the cut is not where the stroke is\n";
    ok = false;
  }
  vtkNew<vtkGeologicBlockScene> scene;
  scene->SetSolids(solids);
  scene->SetZScale(1.5);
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
