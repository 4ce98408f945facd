// `geosketch replay`'s work on the bundled maps: a sketch session fed the
// document's strokes one at a time, as the pen draws them (structures,
// observations and the column there from the start), the solids made again
// after each stroke at the resolution given. Counters: the median and the
// largest time per stroke (ms), and the share of the rocks meshed again per
// stroke (of the rocks the model has after the stroke), and the mean time
// per stroke of each part of the change: the interpretation, the model (its
// solves), the sampling of the functions and the meshing. Threads:
// VTK_SMP_BACKEND_IN_USE / VTK_SMP_MAX_THREADS. Freed memory is kept for
// the next strokes, and the session's working memory reserved before the
// first, as `geosketch replay` does (keepFreedMemory, reserveMemory).
#include "LargeBuffer.h"
#include "MapDocumentIO.h"
#include "SMPParallelFor.h"
#include "SketchSession.h"

#include <vtkSMPTools.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

using namespace geosketch;

namespace
{
void BM_ReplayFig14(benchmark::State& state)
{
  keepFreedMemory();
  const MapDocument document = readMapDocument(GEOSKETCH_DATA_DIR "/maps/fig14-complex.json");
  MapDocument start = document;
  start.strokes.clear();
  SketchSessionOptions options;
  options.solids = std::array<int, 3>{ static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
    static_cast<int>(state.range(2)) };
  options.parallel = smpFor;
  reserveMemory(workingMemoryPerThread(options), smpFor);
  std::vector<double> times;
  double rebuiltShare = 0;
  std::size_t changes = 0;
  double interpretationMs = 0, modelMs = 0, samplingMs = 0, meshingMs = 0;
  for (auto _ : state)
  {
    vtkSMPTools::LocalScope(
      vtkSMPTools::Config(vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend(), true),
      [&]()
      {
        SketchSession session(start, options);
        for (const Stroke& stroke : document.strokes)
        {
          const SketchChange change = session.addStroke(stroke);
          times.push_back(change.milliseconds);
          interpretationMs += change.interpretationMs;
          modelMs += change.modelMs;
          samplingMs += change.samplingMs;
          meshingMs += change.meshingMs;
          const std::size_t rocks = change.rocksRebuilt.size() + change.rocksKept.size();
          if (rocks)
            rebuiltShare += double(change.rocksRebuilt.size()) / double(rocks);
          ++changes;
        }
        benchmark::DoNotOptimize(session.solids().data());
      });
  }
  std::vector<double> sorted = times;
  std::sort(sorted.begin(), sorted.end());
  state.counters["median_ms"] = sorted.empty() ? 0.0 : sorted[sorted.size() / 2];
  state.counters["max_ms"] = sorted.empty() ? 0.0 : sorted.back();
  state.counters["rebuilt_share"] = changes ? rebuiltShare / double(changes) : 0.0;
  state.counters["strokes"] = static_cast<double>(document.strokes.size());
  const double n = changes ? double(changes) : 1.0;
  state.counters["interpret_ms"] = interpretationMs / n;
  state.counters["model_ms"] = modelMs / n;
  state.counters["sample_ms"] = samplingMs / n;
  state.counters["mesh_ms"] = meshingMs / n;
}
}

BENCHMARK(BM_ReplayFig14)->Args({ 50, 50, 18 })->Args({ 100, 100, 36 })->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
