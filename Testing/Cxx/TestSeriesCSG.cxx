// vtkSeriesCSG in a pipeline: the Fig. 14 map gives one closed solid per
// rock (no boundary or non-manifold edges), named blocks with cell data
// rock and series, volumes that tile the model box, and an error naming the
// file for a missing map.
#include "OpenEdges.h"
#include "TestArguments.h"
#include "vtkSeriesCSG.h"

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
  vtkNew<vtkSeriesCSG> csg;
  csg->SetFileName((args.data + "/maps/fig14-complex.json").c_str());
  csg->SetResolution(50, 50, 18);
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

  vtkNew<vtkSeriesCSG> missing;
  missing->SetFileName((args.temporary + "/no-such-map.json").c_str());
  missing->GlobalWarningDisplayOff();
  missing->Update();
  failures += check(std::string(missing->GetLastError()).find("no-such-map.json") != std::string::npos,
    "a missing map is named");
  return failures == 0 ? 0 : 1;
}
