// The block scene's legend keeps long rock names inside the picture
// (vtkGeologicBlockScene): a map whose rocks have names of 44 and 49
// characters (Hamersley's Mount_McRae_Shale_and_Mount_Sylvia_Formation is
// one), rendered at geosketch render's size, 1200 x 900. Every legend text
// ends inside the window and starts right of the middle, and a map of short
// names keeps the legend at 0.8 of the width.
#include "MapPipeline.h"
#include "vtkGeologicBlockScene.h"

#include "vtkCoordinate.h"
#include "vtkNew.h"
#include "vtkPropCollection.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTextActor.h"

#include <algorithm>
#include <iostream>
#include <string>

namespace
{
std::string mapWithRocks(const std::string& base, const std::string& upper)
{
  return R"({"format": "geosketch-map/1",
    "map": {"bounds": [0, 0, 1000, 1000], "bottom": -400, "base_rock": ")" +
    base + R"("},
    "strokes": [{"pen": "contact", "rock": ")" +
    upper + R"(", "points": [[-20, 500], [1020, 500]]}],
    "structures": [{"type": "dip-strike", "at": [500, 300], "dip": 20, "dip_direction": 180}]})";
}

/// The legend texts' horizontal extents in pixels (false when there are none).
bool legendExtent(const std::string& document, double& leftmost, double& rightmost, int& texts)
{
  MapPipeline pipeline(MapPipeline::Text{ document }, 20, 20, 8);
  pipeline.solids->Update();
  vtkNew<vtkGeologicBlockScene> scene;
  scene->SetSolids(pipeline.solids->GetOutput());
  vtkNew<vtkRenderer> renderer;
  scene->Populate(renderer);
  vtkNew<vtkRenderWindow> window;
  window->AddRenderer(renderer);
  window->SetSize(1200, 900);
  window->SetMultiSamples(0);
  window->Render();
  leftmost = 1e300, rightmost = -1e300;
  texts = 0;
  vtkPropCollection* props = renderer->GetViewProps();
  props->InitTraversal();
  for (vtkProp* prop = props->GetNextProp(); prop; prop = props->GetNextProp())
    if (auto* text = vtkTextActor::SafeDownCast(prop))
    {
      // (The box is the text's own extent; its place is the actor's position.)
      double box[4];
      text->GetBoundingBox(renderer, box);
      const int* at = text->GetPositionCoordinate()->GetComputedDisplayValue(renderer);
      leftmost = std::min(leftmost, at[0] + box[0]);
      rightmost = std::max(rightmost, at[0] + box[1]);
      ++texts;
    }
  return texts > 0;
}
}

int TestLegendFitsLongNames(int, char*[])
{
  int failures = 0;
  double left = 0, right = 0;
  int texts = 0;
  if (!legendExtent(mapWithRocks("Basement_of_the_Pilbara_Craton_granite_greenstone", "Mount_McRae_Shale_and_Mount_Sylvia_Formation"),
        left, right, texts) ||
    texts != 2)
  {
    std::cerr << "long names: " << texts << " legend texts, expected 2\n";
    ++failures;
  }
  else
  {
    if (right > 1200)
    {
      std::cerr << "long names: a legend text ends at " << right << " px, beyond the window's 1200\n";
      ++failures;
    }
    if (left < 600)
    {
      std::cerr << "long names: the legend starts at " << left << " px, over the model's half of the picture\n";
      ++failures;
    }
  }
  if (!legendExtent(mapWithRocks("Granite", "Shale"), left, right, texts) || texts != 2)
  {
    std::cerr << "short names: " << texts << " legend texts, expected 2\n";
    ++failures;
  }
  else if (left < 0.8 * 1200 || right > 1200)
  {
    std::cerr << "short names: the legend spans " << left << " to " << right << " px, expected from 0.8 of the width\n";
    ++failures;
  }
  return failures == 0 ? 0 : 1;
}
