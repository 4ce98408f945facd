// What `build` does before it writes, on the bundled Fig. 14 map (two
// series, eight rocks, six dip-strikes, two faults): the document read,
// interpreted and modelled (solve), then the rock solids meshed (all kept,
// not streamed to a writer), at 50x50x18 (replay's default, meant to
// follow the pen), build's default 100x100x36, and 200x200x72 (a fine grid
// whose solids are meant to take at most a second; solids.md, "Speed"). The
// counters split the time: solve, sampling the functions on the grid, and
// extraction (the rocks' sets and their surfaces, CsgTetrahedra.h), in
// seconds. Threads: VTK_SMP_BACKEND_IN_USE / VTK_SMP_MAX_THREADS, or the
// last argument (0: vtkSMPTools' default).
// BM_VolumesFig14: the tetrahedral solids of those rock surfaces (build
// --volume; RockVolumes.h at its defaults), the rocks in parallel, largest
// first, as vtkSeriesCSG does; the surfaces are meshed once, outside the
// timing. Counters: the per-rock phases summed over the rocks (seconds),
// feature curves, repaired and remaining non-manifold boundary edges.
#include "GeologicModel.h"
#include "LargeBuffer.h"
#include "MapDocumentIO.h"
#include "MapModeller.h"
#include "RockSolids.h"
#include "RockVolumes.h"
#include "SMPParallelFor.h"

#include <vtkSMPTools.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>

using namespace geosketch;

namespace
{
void BM_BuildFig14(benchmark::State& state)
{
  if (state.range(3) > 0)
    vtkSMPTools::Initialize(static_cast<int>(state.range(3)));
  RockSolidsOptions options;
  options.nx = static_cast<int>(state.range(0));
  options.ny = static_cast<int>(state.range(1));
  options.nz = static_cast<int>(state.range(2));
  double solve = 0, sampling = 0, extraction = 0;
  std::size_t triangles = 0, exact = 0;
  for (auto _ : state)
  {
    const auto start = std::chrono::steady_clock::now();
    const MapModel map = modelMap(readMapDocument(GEOSKETCH_DATA_DIR "/maps/fig14-complex.json"));
    const GeologicModel& model = *map.model;
    solve += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    RockSolidsReport report;
    std::vector<RockSolid> solids;
    // (As vtkSeriesCSG builds: with nested parallelism, ParallelFor.h.)
    vtkSMPTools::LocalScope(
      vtkSMPTools::Config(vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend(), true),
      [&]() { solids = rockSolids(model, options, smpFor, &report); });
    sampling += report.sampling;
    extraction += report.extraction;
    exact = report.exact;
    triangles = 0;
    for (const auto& s : solids)
      triangles += s.mesh.triangles.size();
    benchmark::DoNotOptimize(solids.data());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["solve_s"] = solve / n;
  state.counters["sampling_s"] = sampling / n;
  state.counters["extraction_s"] = extraction / n;
  state.counters["exact_evaluations"] = static_cast<double>(exact);
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["threads"] = vtkSMPTools::GetEstimatedNumberOfThreads();
}

void BM_VolumesFig14(benchmark::State& state)
{
  RockSolidsOptions options;
  options.nx = static_cast<int>(state.range(0));
  options.ny = static_cast<int>(state.range(1));
  options.nz = static_cast<int>(state.range(2));
  const MapModel map = modelMap(readMapDocument(GEOSKETCH_DATA_DIR "/maps/fig14-complex.json"));
  const auto solids = rockSolids(*map.model, options, smpFor);
  std::vector<std::size_t> order(solids.size());
  for (std::size_t b = 0; b < order.size(); ++b)
    order[b] = b;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y)
    { return solids[x].mesh.triangles.size() > solids[y].mesh.triangles.size(); });
  std::vector<RockVolumeReport> reports(solids.size());
  std::vector<std::size_t> cells(solids.size());
  for (auto _ : state)
  {
    vtkSMPTools::For(0, static_cast<vtkIdType>(solids.size()), 1, [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType k = begin; k < end; ++k)
        {
          const std::size_t b = order[static_cast<std::size_t>(k)];
          const TetrahedralMesh volume = tetrahedralize(solids[b].mesh, {}, &reports[b]);
          cells[b] = volume.tetrahedra.size();
          benchmark::DoNotOptimize(volume.points.data());
        }
      });
  }
  double domain = 0, meshing = 0, repair = 0;
  std::size_t tetrahedra = 0, triangles = 0, curves = 0, repaired = 0, left = 0;
  for (std::size_t b = 0; b < solids.size(); ++b)
  {
    domain += reports[b].domain, meshing += reports[b].meshing, repair += reports[b].repair;
    curves += reports[b].featureCurves, repaired += reports[b].repairedEdges, left += reports[b].nonManifoldEdges;
    tetrahedra += cells[b], triangles += solids[b].mesh.triangles.size();
  }
  state.counters["domain_s"] = domain;
  state.counters["meshing_s"] = meshing;
  state.counters["repair_s"] = repair;
  state.counters["rocks"] = static_cast<double>(solids.size());
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["feature_curves"] = static_cast<double>(curves);
  state.counters["repaired_edges"] = static_cast<double>(repaired);
  state.counters["nonmanifold_edges"] = static_cast<double>(left);
  state.counters["tetrahedra"] = static_cast<double>(tetrahedra);
}
}

BENCHMARK(BM_VolumesFig14)
  ->Args({ 50, 50, 18 })
  ->Args({ 100, 100, 36 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(1);

BENCHMARK(BM_BuildFig14)
  ->Args({ 50, 50, 18, 0 })
  ->Args({ 100, 100, 36, 0 })
  ->Args({ 200, 200, 72, 0 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();

// The process keeps the memory it frees, as the geosketch applications do
// (keepFreedMemory, LargeBuffer.h): a model built again and again as the pen
// moves reuses its buffers. GEOSKETCH_FRESH_MEMORY=1 measures without.
int main(int argc, char** argv)
{
  if (!std::getenv("GEOSKETCH_FRESH_MEMORY"))
    keepFreedMemory();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
    return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
