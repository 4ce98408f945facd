// Image regression tests of the layer-cake illustrator (vtkLayerCakeSource,
// vtkLayerCakeScene): one section of Data/sections (-F) in one view (-W front,
// iso, or iso-heights with the upward faces coloured by height) per test,
// each against its baseline. The sections reproduce the
// paper's figures: folding (Fig. 6), normal and reverse faults (Figs. 2, 7),
// a blind thrust with a river (Fig. 4), several faults with arrows (Fig. 8),
// guided and compression textures (Figs. 9, 13), the illustrative block
// (Figs. 1, 14) and the submerged, translucent top layer (Fig. 15).
#include "TestArguments.h"
#include "vtkLayerCakeScene.h"
#include "vtkLayerCakeSource.h"

#include "vtkNew.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <iostream>
#include <string>

int TestLayerCakeRender(int argc, char* argv[])
{
  const TestArguments args(argc, argv);
  std::string file, view = "iso";
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-F")
      file = argv[i + 1];
    if (std::string(argv[i]) == "-W")
      view = argv[i + 1];
  }
  vtkNew<vtkLayerCakeSource> source;
  source->SetFileName((args.data + "/sections/" + file).c_str());
  source->Update();
  if (*source->GetLastError())
  {
    std::cerr << source->GetLastError() << "\n";
    return 1;
  }
  vtkNew<vtkLayerCakeScene> scene;
  scene->SetModel(source->GetOutput());
  scene->SetView(view.rfind("front", 0) == 0 ? vtkLayerCakeScene::Front : vtkLayerCakeScene::Iso);
  // "iso-heights": every block's upward faces coloured by height.
  scene->SetHeightColors(view.find("heights") != std::string::npos);
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  window->AddRenderer(renderer);
  window->SetSize(640, 420);
  window->SetMultiSamples(0);
  scene->Populate(renderer);
  window->Render();
  const int result = vtkRegressionTestImage(window);
  return result == vtkRegressionTester::PASSED ? 0 : 1;
}
