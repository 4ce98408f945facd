// vtkMapSymbolFilter in a pipeline: the normal-fault map of the data with
// its structures drawn by hand (Data/maps/drawn) gives its two dip-strikes
// and its fault, each with its dip read from the handwriting, its plane's
// normal and strike, and the fault's trace; a stroke added to the strokes'
// polydata reads no symbol again.
#include "MapDocumentIO.h"
#include "StrokePolyData.h"
#include "TestArguments.h"
#include "vtkMapSymbolFilter.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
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

int TestMapSymbolFilter(int argc, char* argv[])
{
  const TestArguments args(argc, argv);
  geosketch::MapDocument document = geosketch::readMapDocument(args.data + "/maps/drawn/fig10-normal-fault.json");
  vtkNew<vtkPolyData> strokes;
  geosketch::mapDocumentToPolyData(document, strokes);
  vtkNew<vtkMapSymbolFilter> symbols;
  symbols->SetInputData(strokes);
  symbols->Update();
  int failures = check(std::string(symbols->GetLastError()).empty(), std::string("no error: ") + symbols->GetLastError());
  vtkPolyData* out = symbols->GetSymbolsOutput();
  failures += check(out->GetNumberOfPoints() == 3 && symbols->GetNumberOfRecognizedSymbols() == 3, "three symbols recognized");
  failures += check(symbols->GetNumberOfGroupsRead() == 3, "three groups read");
  auto* type = vtkStringArray::SafeDownCast(out->GetPointData()->GetAbstractArray("type"));
  auto* hangingWall = vtkStringArray::SafeDownCast(out->GetPointData()->GetAbstractArray("hanging_wall"));
  vtkDataArray* dip = out->GetPointData()->GetArray("dip");
  vtkDataArray* direction = out->GetPointData()->GetArray("dip_direction");
  vtkDataArray* normal = out->GetPointData()->GetNormals();
  vtkDataArray* strike = out->GetPointData()->GetArray("strike");
  failures += check(type && hangingWall && dip && direction && normal && strike, "the symbols' arrays");
  if (failures)
    return failures;
  constexpr double Pi = 3.14159265358979323846;
  // The typed map: dip-strikes at (380, 760) and (620, 240), dip 30 toward
  // 95; a normal fault dipping 60, its hanging wall left of the trace.
  for (vtkIdType i = 0; i < 2; ++i)
  {
    failures += check(type->GetValue(i) == "dip-strike", "a dip-strike");
    failures += check(dip->GetComponent(i, 0) == 30.0, "its dip, read");
    failures += check(std::abs(direction->GetComponent(i, 0) - 95.0) < 1.0, "its dip direction");
    const double d = 30.0 * Pi / 180.0, a = direction->GetComponent(i, 0) * Pi / 180.0;
    const double expected[3] = { std::sin(d) * std::sin(a), std::sin(d) * std::cos(a), std::cos(d) };
    double n[3], t[3];
    normal->GetTuple(i, n);
    strike->GetTuple(i, t);
    failures += check(std::abs(n[0] - expected[0]) + std::abs(n[1] - expected[1]) + std::abs(n[2] - expected[2]) < 1e-9,
      "the bedding's normal");
    failures += check(std::abs(t[0] * n[0] + t[1] * n[1] + t[2] * n[2]) < 1e-9 && std::abs(t[2]) < 1e-12, "the strike, level in the plane");
  }
  failures += check(type->GetValue(2) == "normal-fault" && hangingWall->GetValue(2) == "left", "the fault and its hanging wall");
  failures += check(dip->GetComponent(2, 0) == 60.0, "the fault's dip, read");
  double n[3];
  normal->GetTuple(2, n);
  // (The trace runs east, a little north: the hanging wall, left, is north.)
  failures += check(std::abs(n[2] - 0.5) < 1e-9 && n[1] > 0.8, "the fault plane's normal, up toward the hanging wall");
  failures += check(symbols->GetTracesOutput()->GetNumberOfCells() == 1, "the fault's trace");

  // A cut stroke added: the symbols are kept as they were read.
  geosketch::Stroke cut;
  cut.pen = geosketch::Pen::Cut;
  cut.points = { geosketch::Point2(0, 500), geosketch::Point2(1000, 500) };
  document.strokes.push_back(cut);
  geosketch::mapDocumentToPolyData(document, strokes);
  strokes->Modified();
  symbols->Update();
  failures += check(symbols->GetNumberOfGroupsRead() == 0 && symbols->GetNumberOfGroupsKept() == 3, "nothing read again");
  failures += check(symbols->GetSymbolsOutput()->GetNumberOfPoints() == 3, "the same symbols");
  return failures;
}
