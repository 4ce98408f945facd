// vtkSeriesCSG in a pipeline: the Fig. 14 map gives one closed solid per
// rock (no boundary or non-manifold edges), named blocks with cell data
// rock and series, volumes that tile the model box, and an error naming the
// file for a missing map.
#include "OpenEdges.h"
#include "TestArguments.h"
#include "MapPipeline.h"

#include "vtkImageData.h"

#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMassProperties.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <cmath>
#include <iostream>

namespace
{
int check(bool ok, const std::string& what)
{
  if (!ok)
    std::cerr << "FAILED: " << what << "\n";
  return ok ? 0 : 1;
}
}

int TestSeriesCSG(int argc, char* argv[])
{
  const TestArguments args(argc, argv);
  int failures = 0;
  MapPipeline pipeline((args.data + "/maps/fig14-complex.json").c_str(), 50, 50, 18);
  vtkSeriesCSG* csg = pipeline.solids;
  csg->Update();
  failures += check(std::string(csg->GetLastError()).empty(), csg->GetLastError());
  vtkMultiBlockDataSet* blocks = csg->GetOutput();
  failures += check(blocks->GetNumberOfBlocks() == 8, "eight rocks");
  double total = 0;
  for (unsigned int b = 0; b < blocks->GetNumberOfBlocks(); ++b)
  {
    auto* surface = vtkPolyData::SafeDownCast(blocks->GetBlock(b));
    const std::string name = blocks->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
    failures += check(surface && surface->GetNumberOfCells() > 0, name + ": a surface");
    if (!surface)
      continue;
    auto* rock = vtkStringArray::SafeDownCast(surface->GetCellData()->GetAbstractArray("rock"));
    failures += check(rock && rock->GetValue(0) == name, name + ": cell data rock");
    vtkDataArray* series = surface->GetCellData()->GetArray("series");
    failures += check(series && (series->GetTuple1(0) == 0 || series->GetTuple1(0) == 1), name + ": cell data series");
    failures += check(openEdges(surface) == 0, name + ": closed and 2-manifold");
    vtkNew<vtkMassProperties> mass;
    mass->SetInputData(surface);
    mass->Update();
    const double volume = surface->GetFieldData()->GetArray("Volume")->GetTuple1(0);
    failures += check(std::abs(mass->GetVolume() - volume) < 1e-6 * 4e8,
      name + ": field data Volume " + std::to_string(volume) + " against vtkMassProperties " + std::to_string(mass->GetVolume()));
    total += volume;
  }
  // Even at this coarse sampling (23 m vertically, the beds 25 m thick)
  // the rocks tile the box to rounding.
  failures += check(std::abs(total - 4e8) < 1e-9 * 4e8, "the volumes tile the box: " + std::to_string(total));

  // A missing map fails at the source, which names it; solids without a
  // model upstream say what to connect.
  MapPipeline missing((args.temporary + "/no-such-map.json").c_str(), 10, 10, 5);
  for (vtkObject* stage : std::initializer_list<vtkObject*>{ missing.strokes, missing.contacts, missing.model, missing.solids })
    stage->GlobalWarningDisplayOff();
  missing.solids->Update();
  failures += check(std::string(missing.strokes->GetLastError()).find("no-such-map.json") != std::string::npos,
    "a missing map is named");
  vtkNew<vtkImageData> bare;
  bare->SetDimensions(2, 2, 2);
  vtkNew<vtkSeriesCSG> unconnected;
  unconnected->SetInputData(bare);
  unconnected->Update();
  failures += check(std::string(unconnected->GetLastError()).find("vtkGeologicModelFilter") != std::string::npos,
    std::string("solids without a model say what to connect: ") + unconnected->GetLastError());
  return failures == 0 ? 0 : 1;
}
