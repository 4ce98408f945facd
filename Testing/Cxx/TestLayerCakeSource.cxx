// vtkLayerCakeSource, vtkSectionStrokeSource and vtkLithologyPatternSource in
// a pipeline: a section sketch read from a file, from text and from its
// strokes' polydata (the same layers; Depth replacing the document's), the
// blocks' names and arrays, closed solids whose volumes are the section's area
// times the depth, the strokes' outcomes, LayerAt, the texture map's quality;
// errors name the place.
#include "OpenEdges.h"
#include "TestArguments.h"
#include "vtkLayerCakeSource.h"
#include "vtkLithologyPatternSource.h"
#include "vtkSectionStrokeSource.h"
#include "vtkStrokeSource.h"

#include "vtkCellData.h"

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

  // The section's strokes as polydata (vtkSectionStrokeSource) into the
  // layer cake's input: the same layers, point for point; Depth replaces
  // the document's.
  const std::string file = args.data + "/sections/fig14-illustrative.json";
  vtkNew<vtkSectionStrokeSource> strokes;
  strokes->SetFileName(file.c_str());
  strokes->Update();
  vtkPolyData* lines = strokes->GetOutput();
  check(std::string(strokes->GetLastError()).empty(), "strokes read");
  check(lines->GetNumberOfCells() >= 9, "a polyline per stroke (and a fault's force): " + std::to_string(lines->GetNumberOfCells()));
  auto* operation = vtkStringArray::SafeDownCast(lines->GetCellData()->GetAbstractArray("Operation"));
  check(operation && operation->GetValue(0) == "boundary", "cell data Operation");
  double bounds[6];
  lines->GetBounds(bounds);
  check(bounds[4] == 700 && bounds[5] == 700, "on the face at z = depth");
  vtkNew<vtkLayerCakeSource> piped;
  piped->SetInputConnection(strokes->GetOutputPort());
  piped->Update();
  check(std::string(piped->GetLastError()).empty(), std::string("layer cake from the strokes: ") + piped->GetLastError());
  auto* pipedLayers = vtkMultiBlockDataSet::SafeDownCast(piped->GetOutput()->GetBlock(0));
  check(pipedLayers && layers && pipedLayers->GetNumberOfBlocks() == layers->GetNumberOfBlocks(), "the same blocks");
  for (unsigned int b = 0; pipedLayers && layers && b < layers->GetNumberOfBlocks() && b < pipedLayers->GetNumberOfBlocks(); ++b)
  {
    auto* x = vtkPolyData::SafeDownCast(layers->GetBlock(b));
    auto* y = vtkPolyData::SafeDownCast(pipedLayers->GetBlock(b));
    bool same = x && y && x->GetNumberOfPoints() == y->GetNumberOfPoints();
    for (vtkIdType i = 0; same && i < x->GetNumberOfPoints(); ++i)
    {
      double p[3], q[3];
      x->GetPoint(i, p);
      y->GetPoint(i, q);
      same = p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
    }
    check(same, "layer block " + std::to_string(b) + " point for point");
  }
  piped->SetDepth(50);
  piped->Update();
  double extent[6];
  vtkPolyData::SafeDownCast(vtkMultiBlockDataSet::SafeDownCast(piped->GetOutput()->GetBlock(0))->GetBlock(0))->GetBounds(extent);
  check(extent[4] == 0 && extent[5] == 50, "Depth 50: the block 50 deep (" + std::to_string(extent[5]) + ")");
  vtkNew<vtkPolyData> bare;
  vtkNew<vtkLayerCakeSource> noDocument;
  noDocument->SetInputData(bare);
  noDocument->Update();
  check(std::string(noDocument->GetLastError()).find("SectionDocument") != std::string::npos,
    std::string("polydata without a document is refused: ") + noDocument->GetLastError());
  check(vtkSectionStrokeSource::CanReadFile(file.c_str()) == 1 && vtkStrokeSource::CanReadFile(file.c_str()) == 0,
    "the section reader reads a section, the map reader does not");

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
