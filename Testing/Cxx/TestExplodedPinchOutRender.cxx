// Image regression test: the exploded view of the Fig. 11 step 3 model:
// the limestone thins out against the unconformity at a low angle, and its
// edge there is a smooth line, not the teeth that sampling the minimum of
// its terms left where the bed is thinner than the grid.
#include "TestArguments.h"
#include "vtkExplodeRocks.h"
#include "vtkGeologicBlockScene.h"
#include "MapPipeline.h"

#include "vtkCamera.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <iostream>
#include <string>

int TestExplodedPinchOutRender(int argc, char* argv[])
{
  const TestArguments args(argc, argv);
  const std::string map = args.data + "/maps/fig11-unconformity-step3.json";
  MapPipeline pipeline(map.c_str(), 60, 60, 22);
  vtkSeriesCSG* csg = pipeline.solids;
  vtkNew<vtkExplodeRocks> explode;
  explode->SetInputConnection(csg->GetOutputPort());
  explode->SetGap(80);
  explode->Update();
  if (*csg->GetLastError() || explode->GetOutput()->GetNumberOfBlocks() != 6)
  {
    std::cerr << "FAILED: six rocks expected: " << csg->GetLastError() << "\n";
    return 1;
  }
  vtkNew<vtkGeologicBlockScene> scene;
  scene->SetSolids(explode->GetOutput());
  vtkNew<vtkRenderer> renderer;
  scene->Populate(renderer);
  vtkNew<vtkRenderWindow> window;
  window->AddRenderer(renderer);
  window->SetSize(760, 600);
  window->SetMultiSamples(0);
  window->Render();
  const int result = vtkRegressionTestImage(window);
  return result == vtkRegressionTester::PASSED ? 0 : 1;
}
