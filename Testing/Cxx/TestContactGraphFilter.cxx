// vtkContactGraphFilter in a pipeline: strokes from a document (or from a
// .vtp of them) to regions with rock and series, and contacts with the
// unconformity flag. The worked example: Sandstone (series 1) above an
// unconformity (stroke 0); Shale and Limestone in series 0.
#include "TestArguments.h"
#include "vtkContactGraphFilter.h"
#include "vtkStrokeSource.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTriangle.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <cmath>
#include <iostream>
#include <map>

namespace
{
int check(bool ok, const std::string& what)
{
  if (!ok)
    std::cerr << "FAILED: " << what << "\n";
  return ok ? 0 : 1;
}

int checkGraph(vtkContactGraphFilter* filter)
{
  int failures = 0;
  vtkPolyData* regions = filter->GetRegionsOutput();
  vtkPolyData* contacts = filter->GetContactsOutput();
  auto* rock = vtkStringArray::SafeDownCast(regions->GetCellData()->GetAbstractArray("rock"));
  vtkDataArray* series = regions->GetCellData()->GetArray("series");
  failures += check(rock && series, "region arrays");
  if (failures)
    return failures;
  // Area per rock from the triangles; the whole map is 2000 x 1000.
  std::map<std::string, double> area;
  std::map<std::string, int> seriesOf;
  double total = 0.0;
  for (vtkIdType c = 0; c < regions->GetNumberOfCells(); ++c)
  {
    vtkCell* cell = regions->GetCell(c);
    double p0[3], p1[3], p2[3];
    cell->GetPoints()->GetPoint(0, p0);
    cell->GetPoints()->GetPoint(1, p1);
    cell->GetPoints()->GetPoint(2, p2);
    const double a = vtkTriangle::TriangleArea(p0, p1, p2);
    area[rock->GetValue(c)] += a;
    total += a;
    seriesOf[rock->GetValue(c)] = static_cast<int>(series->GetComponent(c, 0));
  }
  failures += check(std::abs(total - 2000.0 * 1000.0) < 1.0, "regions tile the map");
  failures += check(area.size() == 3, "three rocks");
  failures += check(seriesOf["Sandstone"] == 1 && seriesOf["Shale"] == 0 && seriesOf["Limestone"] == 0,
    "series of each rock");
  // Sandstone: the north-west corner cut off by stroke 0; the polygon of the
  // stroke's own points and the map corner has 134,231 square units (the
  // smoothed curve differs by a few percent).
  failures += check(std::abs(area["Sandstone"] - 134231.0) < 0.03 * 134231.0, "Sandstone area");
  failures += check(area["Limestone"] > area["Sandstone"], "Limestone east of stroke 1");

  vtkDataArray* unconformity = contacts->GetCellData()->GetArray("unconformity");
  vtkDataArray* stroke = contacts->GetCellData()->GetArray("stroke");
  failures += check(unconformity && stroke, "contact arrays");
  if (failures)
    return failures;
  int unconformities = 0, conformable = 0;
  for (vtkIdType c = 0; c < contacts->GetNumberOfCells(); ++c)
  {
    const bool u = unconformity->GetComponent(c, 0) != 0;
    const int s = static_cast<int>(stroke->GetComponent(c, 0));
    failures += check(u == (s == 0), "only stroke 0 is an unconformity");
    (u ? unconformities : conformable)++;
  }
  failures += check(unconformities >= 1 && conformable == 1, "contact pieces");
  failures += check(filter->GetNumberOfRejectedStrokes() == 0, "no stroke rejected");
  return failures;
}
}

int TestContactGraphFilter(int argc, char* argv[])
{
  const TestArguments args(argc, argv);
  vtkNew<vtkStrokeSource> source;
  source->SetFileName((args.shared + "/examples/unconformity.json").c_str());
  vtkNew<vtkContactGraphFilter> graph;
  graph->SetInputConnection(source->GetOutputPort());
  graph->Update();
  int failures = checkGraph(graph);

  // The same strokes through a .vtp file.
  const std::string file = args.temporary + "/TestContactGraphFilter.vtp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(source->GetOutputPort());
  writer->SetFileName(file.c_str());
  writer->Write();
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  vtkNew<vtkContactGraphFilter> fromFile;
  fromFile->SetInputConnection(reader->GetOutputPort());
  fromFile->Update();
  failures += checkGraph(fromFile);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
