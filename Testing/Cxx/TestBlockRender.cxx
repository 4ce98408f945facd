// Image regression test: the block model of the Fig. 14 map (vtkSeriesCSG,
// vtkGeologicBlockScene): the anticline of the older series on the south
// face, the unconformity and the younger series in the south-east, both
// faults offsetting the layers, rock colours from the legend, a legend in
// age order.
#include "TestArguments.h"
#include "vtkGeologicBlockScene.h"
#include "MapPipeline.h"

#include "vtkNew.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

int TestBlockRender(int argc, char* argv[])
{
  const TestArguments args(argc, argv);
  const std::string map = args.data + "/maps/fig14-complex.json";
  MapPipeline pipeline(map.c_str(), 100, 100, 36); // the default of `build`
  vtkSeriesCSG* csg = pipeline.solids;
  csg->Update();
  vtkNew<vtkGeologicBlockScene> scene;
  scene->SetSolids(csg->GetOutput());
  scene->SetZScale(1.5);
  vtkNew<vtkRenderer> renderer;
  scene->Populate(renderer);
  vtkNew<vtkRenderWindow> window;
  window->AddRenderer(renderer);
  window->SetSize(640, 420);
  window->SetMultiSamples(0);
  window->Render();
  const int result = vtkRegressionTestImage(window);
  return result == vtkRegressionTester::PASSED ? 0 : 1;
}
