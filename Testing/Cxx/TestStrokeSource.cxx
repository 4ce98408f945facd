// vtkStrokeSource: a document's strokes as polylines with their attributes,
// written to .vtp and read back unchanged.
#include "TestArguments.h"
#include "vtkStrokeSource.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <cmath>
#include <iostream>

namespace
{
int check(bool ok, const char* what)
{
  if (!ok)
    std::cerr << "FAILED: " << what << "\n";
  return ok ? 0 : 1;
}

int checkStrokes(vtkPolyData* pd)
{
  int failures = 0;
  failures += check(pd->GetNumberOfCells() == 2, "two strokes");
  failures += check(pd->GetNumberOfPoints() == 40 + 20, "all points kept");
  auto* pen = vtkStringArray::SafeDownCast(pd->GetCellData()->GetAbstractArray("Pen"));
  auto* rock = vtkStringArray::SafeDownCast(pd->GetCellData()->GetAbstractArray("Rock"));
  auto* side = vtkStringArray::SafeDownCast(pd->GetCellData()->GetAbstractArray("Side"));
  vtkDataArray* order = pd->GetCellData()->GetArray("Order");
  vtkDataArray* time = pd->GetPointData()->GetArray("Time");
  failures += check(pen && rock && side && order && time, "arrays present");
  if (failures)
    return failures;
  failures += check(pen->GetValue(0) == "contact" && pen->GetValue(1) == "contact", "Pen");
  failures += check(rock->GetValue(0) == "Sandstone" && rock->GetValue(1) == "Limestone", "Rock");
  failures += check(side->GetValue(0).empty() && side->GetValue(1) == "right", "Side");
  failures += check(order->GetComponent(0, 0) == 0 && order->GetComponent(1, 0) == 1, "Order");
  failures += check(std::isnan(time->GetComponent(0, 0)), "Time is NaN without times");
  double p[3];
  pd->GetPoint(0, p);
  failures += check(p[0] == -50.0 && p[1] == 600.0 && p[2] == 0.0, "first point at the map top");
  vtkDataArray* bounds = pd->GetFieldData()->GetArray("MapBounds");
  failures += check(bounds && bounds->GetNumberOfTuples() == 4 && bounds->GetComponent(2, 0) == 2000,
    "MapBounds");
  vtkDataArray* bottom = pd->GetFieldData()->GetArray("MapBottom");
  failures += check(bottom && bottom->GetComponent(0, 0) == -500, "MapBottom");
  auto* base = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("BaseRock"));
  failures += check(base && base->GetValue(0) == "Shale", "BaseRock");
  return failures;
}
}

int TestStrokeSource(int argc, char* argv[])
{
  const TestArguments args(argc, argv);
  vtkNew<vtkStrokeSource> source;
  source->SetFileName((args.shared + "/examples/unconformity.json").c_str());
  source->Update();
  int failures = checkStrokes(source->GetOutput());

  const std::string file = args.temporary + "/TestStrokeSource.vtp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(source->GetOutputPort());
  writer->SetFileName(file.c_str());
  failures += check(writer->Write() == 1, "write .vtp");
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  failures += checkStrokes(reader->GetOutput());

  // A malformed document fails the request with the file and pointer.
  const std::string bad = args.temporary + "/bad.json";
  {
    FILE* f = std::fopen(bad.c_str(), "w");
    std::fputs("{\"format\": \"geosketch-map/1\", \"map\": {\"bounds\": [0, 0, 1], \"bottom\": -1}}", f);
    std::fclose(f);
  }
  vtkNew<vtkStrokeSource> broken;
  broken->SetFileName(bad.c_str());
  broken->GlobalWarningDisplayOff();
  broken->Update();
  const std::string error = broken->GetLastError();
  failures += check(error.find("bad.json") != std::string::npos &&
      error.find("/map/bounds") != std::string::npos,
    "error names the file and pointer");
  failures += check(broken->GetOutput()->GetNumberOfCells() == 0, "no output on error");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
