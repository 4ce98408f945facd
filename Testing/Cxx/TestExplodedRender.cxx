// Image regression test: the exploded view of the Fig. 14 model
// (vtkSeriesCSG, vtkExplodeRocks, vtkGeologicBlockScene): the eight rocks
// pulled apart in age order, the oldest (Dolomite, the anticline's core) at
// the bottom, the younger series' rocks on top.
#include "TestArguments.h"
#include "vtkExplodeRocks.h"
#include "vtkGeologicBlockScene.h"
#include "MapPipeline.h"

#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <iostream>

int TestExplodedRender(int argc, char* argv[])
{
  const TestArguments args(argc, argv);
  const std::string map = args.data + "/maps/fig14-complex.json";
  MapPipeline pipeline(map.c_str(), 80, 80, 30);
  vtkSeriesCSG* csg = pipeline.solids;
  vtkNew<vtkExplodeRocks> explode;
  explode->SetInputConnection(csg->GetOutputPort());
  explode->SetGap(220);
  explode->SetZScale(1.5);
  explode->Update();
  // Each rock moved up by Gap times its age rank: Dolomite (rank 0) stays.
  auto* dolomite = vtkPolyData::SafeDownCast(explode->GetOutput()->GetBlock(0));
  auto* original = vtkPolyData::SafeDownCast(csg->GetOutput()->GetBlock(0));
  if (!dolomite || !original || dolomite->GetBounds()[4] != original->GetBounds()[4])
  {
    std::cerr << "FAILED: the oldest rock moved\n";
    return 1;
  }
  vtkNew<vtkGeologicBlockScene> scene;
  scene->SetSolids(explode->GetOutput());
  vtkNew<vtkRenderer> renderer;
  scene->Populate(renderer);
  vtkNew<vtkRenderWindow> window;
  window->AddRenderer(renderer);
  window->SetSize(680, 760);
  window->SetMultiSamples(0);
  window->Render();
  const int result = vtkRegressionTestImage(window);
  return result == vtkRegressionTester::PASSED ? 0 : 1;
}
