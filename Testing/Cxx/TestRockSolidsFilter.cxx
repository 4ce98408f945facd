// vtkRockSolidsFilter and vtkPolylineCutRocks, the one-stage filters of the
// ParaView plugin, in a plain VTK pipeline:
// - strokes -> vtkRockSolidsFilter gives the blocks of strokes ->
//   vtkGeologicModelFilter -> vtkSeriesCSG, point for point;
// - a piece request (k of N, as MPI ranks ask) gives one block per rock of
//   the model on every piece (and one "(volume)" block each with Volume), the pieces' volumes adding up to the whole
//   grid's rocks within 1e-6 of the box, each piece a part of the box, and
//   no triangle left on a face between pieces;
// - vtkPolylineCutRocks cuts along the map's own cut stroke as vtkSeriesCSG
//   with that vtkPolylineCutFunction does, and along a given line (x = 500
//   northward: the east half removed) keeps the west half of every rock;
// - vtkStrokeSource::CanReadFile tells a map from a section sketch.
#include "MapPipeline.h"
#include "TestArguments.h"

#include "PolylineCut.h"
#include "MapDocumentIO.h"
#include "vtkPolylineCutFunction.h"
#include "vtkPolylineCutRocks.h"
#include "vtkRockSolidsFilter.h"

#include "vtkCompositeDataSet.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <iostream>
#include <map>
#include <string>

namespace
{
int check(bool ok, const std::string& what)
{
  if (!ok)
    std::cerr << "FAILED: " << what << "\n";
  return ok ? 0 : 1;
}

std::map<std::string, double> volumes(vtkMultiBlockDataSet* blocks)
{
  std::map<std::string, double> out;
  for (unsigned int b = 0; b < blocks->GetNumberOfBlocks(); ++b)
    if (auto* surface = vtkPolyData::SafeDownCast(blocks->GetBlock(b)))
      if (vtkDataArray* v = surface->GetFieldData()->GetArray("Volume"))
        out[blocks->GetMetaData(b)->Get(vtkCompositeDataSet::NAME())] += v->GetTuple1(0);
  return out;
}

bool samePolyData(vtkPolyData* a, vtkPolyData* b)
{
  if (!a || !b || a->GetNumberOfPoints() != b->GetNumberOfPoints() || a->GetNumberOfCells() != b->GetNumberOfCells())
    return false;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2])
      return false;
  }
  return true;
}
}

int TestRockSolidsFilter(int argc, char* argv[])
{
  const TestArguments args(argc, argv);
  int failures = 0;
  const std::string map = args.data + "/maps/fig14-complex.json";
  const double box = 1000.0 * 1000.0 * 400.0;

  // One stage = the two stages.
  vtkNew<vtkStrokeSource> strokes;
  strokes->SetFileName(map.c_str());
  vtkNew<vtkRockSolidsFilter> solids;
  solids->SetInputConnection(strokes->GetOutputPort());
  solids->SetResolution(40, 40, 16);
  solids->Update();
  failures += check(std::string(solids->GetLastError()).empty(), solids->GetLastError());
  MapPipeline two(map, 40, 40, 16);
  two.solids->Update();
  vtkMultiBlockDataSet* one = solids->GetOutput();
  vtkMultiBlockDataSet* reference = two.solids->GetOutput();
  failures += check(one->GetNumberOfBlocks() == 8 && reference->GetNumberOfBlocks() == 8, "eight rocks");
  for (unsigned int b = 0; b < one->GetNumberOfBlocks() && b < reference->GetNumberOfBlocks(); ++b)
    failures += check(samePolyData(vtkPolyData::SafeDownCast(one->GetBlock(b)), vtkPolyData::SafeDownCast(reference->GetBlock(b))),
      "block " + std::to_string(b) + " as vtkGeologicModelFilter + vtkSeriesCSG make it");
  const std::map<std::string, double> whole = volumes(one);
  failures += check(solids->GetSampledModel() != nullptr, "the model handed down");

  // Pieces.
  for (int pieces : { 2, 3 })
  {
    std::map<std::string, double> sum;
    for (int k = 0; k < pieces; ++k)
    {
      vtkNew<vtkRockSolidsFilter> part;
      part->SetInputConnection(strokes->GetOutputPort());
      part->SetResolution(40, 40, 16);
      part->UpdatePiece(k, pieces, 0);
      vtkMultiBlockDataSet* blocks = part->GetOutput();
      const std::string which = "piece " + std::to_string(k) + " of " + std::to_string(pieces);
      failures += check(blocks->GetNumberOfBlocks() == 8, which + ": a block per rock");
      double here = 0;
      for (const auto& [name, v] : volumes(blocks))
      {
        sum[name] += v;
        here += v;
      }
      failures += check(here > 0.05 * box && here < 0.95 * box, which + ": a part of the box (" + std::to_string(here / box) + ")");
      // No triangle on the inner faces (x = 0 + k * 8 * spacing, the pieces split along x at coarse cells).
      for (unsigned int b = 0; b < blocks->GetNumberOfBlocks(); ++b)
      {
        auto* surface = vtkPolyData::SafeDownCast(blocks->GetBlock(b));
        if (!surface)
          continue;
        int onInner = 0;
        const double spacing = 1000.0 / 39;
        for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
        {
          double bounds[6];
          surface->GetCellBounds(c, bounds);
          if (bounds[1] - bounds[0] < 1e-6 * spacing && bounds[0] > 1e-3 && bounds[1] < 1000 - 1e-3)
            onInner += std::abs(std::round(bounds[0] / (8 * spacing)) * 8 * spacing - bounds[0]) < 1e-6 * spacing;
        }
        failures += check(onInner == 0, which + ": " + std::to_string(onInner) + " triangles on an inner face");
      }
    }
    for (const auto& [name, v] : whole)
      failures += check(std::abs(sum[name] - v) <= 1e-6 * box,
        name + ": the pieces' volumes add up to the whole (" + std::to_string(pieces) + " pieces)");
  }

  // Pieces with the tetrahedral solids: the surfaces, then the "(volume)"
  // blocks, one per rock each, on every piece.
  {
    vtkNew<vtkStrokeSource> fault;
    fault->SetFileName((args.data + "/maps/fig10-normal-fault.json").c_str());
    for (int k = 0; k < 2; ++k)
    {
      vtkNew<vtkRockSolidsFilter> part;
      part->SetInputConnection(fault->GetOutputPort());
      part->SetResolution(30, 30, 12);
      part->VolumeOn();
      part->UpdatePiece(k, 2, 0);
      vtkMultiBlockDataSet* blocks = part->GetOutput();
      const unsigned int n = blocks->GetNumberOfBlocks();
      failures += check(n == 8, "piece " + std::to_string(k) + " with Volume: 4 rocks, surfaces and volumes (" + std::to_string(n) + ")");
      for (unsigned int b = 0; b < n; ++b)
      {
        const std::string name = blocks->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
        const bool volume = name.size() > 9 && name.compare(name.size() - 9, 9, " (volume)") == 0;
        failures += check(volume == (b >= n / 2), name + ": surfaces first, then volumes");
        failures += check(volume ? blocks->GetBlock(b)->IsA("vtkUnstructuredGrid") : blocks->GetBlock(b)->IsA("vtkPolyData"),
          name + ": its kind of block");
      }
    }
  }

  // The cut along the map's cut stroke = vtkSeriesCSG with that function.
  vtkNew<vtkPolylineCutRocks> cut;
  cut->SetInputConnection(solids->GetOutputPort());
  cut->Update();
  failures += check(cut->GetCut() && std::string(cut->GetLastError()).empty(), "cut along the map's stroke");
  const auto cutLine = geosketch::documentCut(geosketch::readMapDocument(map), map);
  failures += check(cutLine.has_value(), "Fig. 14 has a cut stroke");
  if (cutLine)
  {
    vtkNew<vtkPoints> points;
    for (const auto& p : cutLine->points())
      points->InsertNextPoint(p.x(), p.y(), 0.0);
    vtkNew<vtkPolylineCutFunction> function;
    function->SetPoints(points);
    two.solids->SetCutFunction(function);
    two.solids->Update();
    const auto a = volumes(cut->GetOutput()), b = volumes(two.solids->GetOutput());
    for (const auto& [name, v] : b)
      failures += check(a.count(name) && std::abs(a.at(name) - v) <= 1e-12 * box, name + ": cut as vtkSeriesCSG cuts it");
  }
  // A given line: x = 500 drawn northward, its right-hand (east) side removed.
  cut->AddPolylinePoint(500, -10);
  cut->AddPolylinePoint(500, 1010);
  failures += check(cut->GetNumberOfPolylinePoints() == 2, "two points");
  cut->Update();
  double kept = 0;
  for (const auto& [name, v] : volumes(cut->GetOutput()))
    kept += v;
  failures += check(std::abs(kept - 0.5 * box) < 0.01 * box, "the west half kept (" + std::to_string(kept / box) + ")");
  failures += check(cut->GetOutput()->GetNumberOfBlocks() == one->GetNumberOfBlocks(), "the input's blocks");

  // Which reader.
  failures += check(vtkStrokeSource::CanReadFile(map.c_str()) == 1, "a map sketch is read");
  failures += check(vtkStrokeSource::CanReadFile((args.data + "/sections/fig14-illustrative.json").c_str()) == 0,
    "a section sketch is not");
  failures += check(vtkStrokeSource::CanReadFile((args.data + "/no-such-file.json").c_str()) == 0, "a missing file is not");
  return failures == 0 ? 0 : 1;
}
