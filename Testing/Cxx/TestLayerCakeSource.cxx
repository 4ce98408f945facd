// vtkLayerCakeSource and vtkLithologyPatternSource in a pipeline: a section
// sketch read from a file and from text, the blocks' names and arrays, closed
// solids whose volumes are the section's area times the depth, the strokes'
// outcomes, LayerAt, the texture map's quality; errors name the place.
#include "OpenEdges.h"
#include "TestArguments.h"
#include "vtkLayerCakeSource.h"
#include "vtkLithologyPatternSource.h"

#include "vtkCleanPolyData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMassProperties.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <cmath>
#include <iostream>
#include <string>

namespace
{
int failures = 0;
void check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++failures;
  }
}
}

int TestLayerCakeSource(int argc, char* argv[])
{
  const TestArguments args(argc, argv);
  vtkNew<vtkLayerCakeSource> source;
  source->SetFileName((args.data + "/sections/fig14-illustrative.json").c_str());
  source->Update();
  check(std::string(source->GetLastError()).empty(), "no error");
  vtkMultiBlockDataSet* model = source->GetOutput();
  check(model->GetNumberOfBlocks() == 3, "layers, drawings and faults");
  auto* layers = vtkMultiBlockDataSet::SafeDownCast(model->GetBlock(0));
  check(layers && layers->GetNumberOfBlocks() >= 6, "a block per layer at least");
  check(source->GetNumberOfLayers() == 6, "six layers");
  check(source->GetNumberOfStrokes() == 9, "nine strokes");
  for (int i = 0; i < source->GetNumberOfStrokes(); ++i)
    check(source->GetStrokeAccepted(i) && source->GetStrokeRule(i).empty(), "stroke accepted");
  check(source->GetStrokeOperation(6) == "fault", "stroke 6 is a fault");
  check(source->LayerAt(600, 20) == 0 && source->LayerAt(600, 480) == 5 && source->LayerAt(-1, 20) == -1,
    "LayerAt");
  check(source->GetFlippedTriangles() == 0, "no flipped triangle");
  check(source->GetMeanAngleDistortion() < 2.0, "conformal: under 2 degrees on average");
  std::cout << "mean angle distortion " << source->GetMeanAngleDistortion() << " degrees\n";

  double volume = 0;
  for (unsigned int b = 0; layers && b < layers->GetNumberOfBlocks(); ++b)
  {
    auto* poly = vtkPolyData::SafeDownCast(layers->GetBlock(b));
    check(poly != nullptr, "a polydata block");
    if (!poly)
      continue;
    const std::string name = layers->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
    check(name.rfind("layer", 0) == 0, "named layer<i>: " + name);
    check(poly->GetPointData()->GetTCoords() != nullptr, "TCoords");
    check(poly->GetPointData()->GetNormals() != nullptr, "Normals");
    check(poly->GetPointData()->GetArray("Elevation") != nullptr, "Elevation");
    check(poly->GetFieldData()->GetArray("Layer") != nullptr, "Layer");
    auto* pattern = vtkStringArray::SafeDownCast(poly->GetFieldData()->GetAbstractArray("Pattern"));
    check(pattern && !pattern->GetValue(0).empty(), "Pattern");
    vtkNew<vtkCleanPolyData> merge;
    merge->SetInputData(poly);
    merge->SetTolerance(0);
    merge->Update();
    check(openEdges(merge->GetOutput()) == 0, "closed: " + name);
    vtkNew<vtkMassProperties> mass;
    mass->SetInputData(merge->GetOutput());
    volume += mass->GetVolume();
  }
  const double box = 1200.0 * 500 * 700;
  check(std::abs(volume - box) < 1e-6 * box, "the blocks fill the block");

  // The same from text; an error names the place.
  vtkNew<vtkLayerCakeSource> text;
  text->SetFileName("inline.json");
  text->SetDocumentText(R"({"format": "geosketch-section/1", "section": {"width": 100, "height": 40, "depth": 60},
    "layers": [], "strokes": [{"op": "boundary", "points": [[0, 10], [100, 20]]}]})");
  text->Update();
  check(text->GetNumberOfLayers() == 2 && text->LayerAt(50, 14) == 0 && text->LayerAt(50, 16) == 1, "from text");
  text->SetDocumentText(R"({"format": "geosketch-section/1", "section": {"width": 100, "height": 40, "depth": 60},
    "layers": [], "strokes": [{"op": "boundary", "points": [[0, 10]]}]})");
  text->Update();
  check(std::string(text->GetLastError()).find("/strokes/0/points") != std::string::npos,
    std::string("error names the place: ") + text->GetLastError());

  vtkNew<vtkLithologyPatternSource> tile;
  tile->SetPattern("limestone");
  tile->SetSize(64);
  tile->Update();
  int dims[3];
  tile->GetOutput()->GetDimensions(dims);
  check(dims[0] == 64 && dims[1] == 64 && tile->GetOutput()->GetNumberOfScalarComponents() == 3, "a 64x64 RGB tile");
  tile->SetPattern("marble");
  tile->Update();
  check(std::string(tile->GetLastError()).find("limestone") != std::string::npos, "unknown pattern lists the names");
  return failures == 0 ? 0 : 1;
}
