// `interpret` on generated maps of N contact strokes of 200 points each:
// wavy layer contacts drawn edge to edge, south to north, each closing the
// strip south of it, and one dip-strike that orders all N+1 rocks.
// Reports the time per map and its growth with N (Google Benchmark's
// complexity fit).
// BM_BuildFig14Graph / BM_CloneFig14Graph: the contacts graph of the
// bundled Fig. 14 map built from its strokes, and copied (ContactGraph's
// clone, as a sketch session keeps one copy per stroke for undo);
// BM_CloneLayeredGraph: the copy of the N-stroke maps' graphs.
#include "MapDocumentIO.h"
#include "MapInterpretation.h"

#include <benchmark/benchmark.h>

#include <cmath>

using namespace geosketch;

namespace
{
MapDocument layeredMap(int strokes, int pointsPerStroke)
{
  MapDocument doc;
  const double width = 10000.0, height = 10000.0;
  doc.map.bounds = { 0, 0, width, height };
  doc.map.bottom = -2000;
  doc.map.baseRock = "Top";
  const double spacing = height / (strokes + 1);
  for (int i = 0; i < strokes; ++i)
  {
    Stroke s;
    s.pen = Pen::Contact;
    s.rock = "R" + std::to_string(i);
    s.side = Side::Right; // south of an eastward stroke
    const double y0 = spacing * (i + 1);
    for (int k = 0; k < pointsPerStroke; ++k)
    {
      const double t = double(k) / (pointsPerStroke - 1);
      const double x = -0.02 * width + 1.04 * width * t;
      const double y = y0 + 0.25 * spacing * std::sin(2 * M_PI * (3 * t + 0.37 * i));
      s.points.emplace_back(x, y);
    }
    doc.strokes.push_back(std::move(s));
  }
  Structure dip;
  dip.type = StructureType::DipStrike;
  dip.at = { 0.5 * width, 0.5 * spacing };
  dip.dip = 20;
  dip.dipDirection = 0; // younger to the north
  doc.structures.push_back(dip);
  return doc;
}

void BM_Interpret(benchmark::State& state)
{
  const MapDocument doc = layeredMap(static_cast<int>(state.range(0)), 200);
  std::size_t edges = 0;
  bool ordered = false;
  for (auto _ : state)
  {
    MapInterpretation result = interpretMap(doc);
    edges = result.graph->edgeCount();
    ordered = result.series.size() == 1 && result.series[0].ordered;
    benchmark::DoNotOptimize(result);
  }
  state.counters["graph_edges"] = static_cast<double>(edges);
  state.counters["ordered"] = ordered ? 1 : 0;
  state.SetComplexityN(state.range(0));
}
/// N closed loops (islands) in a grid inside one region: every loop splits
/// the same big face, whose holes CGAL must relocate on each split.
MapDocument islandMap(int loops, int pointsPerLoop)
{
  MapDocument doc;
  doc.map.bounds = { 0, 0, 10000, 10000 };
  doc.map.bottom = -2000;
  doc.map.baseRock = "Host";
  const int side = static_cast<int>(std::ceil(std::sqrt(double(loops))));
  const double cell = 10000.0 / side;
  for (int i = 0; i < loops; ++i)
  {
    Stroke s;
    s.pen = Pen::Contact;
    s.rock = "Inlier";
    const double cx = cell * (i % side + 0.5), cy = cell * (i / side + 0.5);
    for (int k = 0; k < pointsPerLoop; ++k)
    {
      const double a = 2 * M_PI * k / pointsPerLoop;
      s.points.emplace_back(cx + 0.3 * cell * std::cos(a), cy + 0.3 * cell * std::sin(a));
    }
    doc.strokes.push_back(std::move(s));
  }
  return doc;
}

void BM_InterpretIslands(benchmark::State& state)
{
  const MapDocument doc = islandMap(static_cast<int>(state.range(0)), 200);
  std::size_t regions = 0;
  for (auto _ : state)
  {
    MapInterpretation result = interpretMap(doc);
    regions = result.graph->regions().size();
    benchmark::DoNotOptimize(result);
  }
  state.counters["regions"] = static_cast<double>(regions);
  state.SetComplexityN(state.range(0));
}

MapDocument fig14()
{
  return readMapDocument(GEOSKETCH_DATA_DIR "/maps/fig14-complex.json");
}

std::vector<std::string> legendOf(const MapDocument& doc)
{
  std::vector<std::string> legend;
  for (const auto& r : doc.rocks)
    legend.push_back(r.name);
  return legend;
}

void BM_BuildFig14Graph(benchmark::State& state)
{
  const MapDocument doc = fig14();
  const std::vector<std::string> legend = legendOf(doc);
  std::size_t edges = 0;
  for (auto _ : state)
  {
    std::vector<StrokeOutcome> outcomes;
    const auto graph = buildContactGraph(doc.map, doc.strokes, outcomes, legend);
    edges = graph->edgeCount();
    benchmark::DoNotOptimize(graph.get());
  }
  state.counters["graph_edges"] = static_cast<double>(edges);
}

void BM_CloneFig14Graph(benchmark::State& state)
{
  const MapDocument doc = fig14();
  std::vector<StrokeOutcome> outcomes;
  const auto graph = buildContactGraph(doc.map, doc.strokes, outcomes, legendOf(doc));
  for (auto _ : state)
  {
    const auto copy = graph->clone();
    benchmark::DoNotOptimize(copy.get());
  }
  state.counters["graph_edges"] = static_cast<double>(graph->edgeCount());
}

void BM_CloneLayeredGraph(benchmark::State& state)
{
  const MapDocument doc = layeredMap(static_cast<int>(state.range(0)), 200);
  std::vector<StrokeOutcome> outcomes;
  const auto graph = buildContactGraph(doc.map, doc.strokes, outcomes);
  for (auto _ : state)
  {
    const auto copy = graph->clone();
    benchmark::DoNotOptimize(copy.get());
  }
  state.counters["graph_edges"] = static_cast<double>(graph->edgeCount());
  state.SetComplexityN(state.range(0));
}
}

BENCHMARK(BM_BuildFig14Graph)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CloneFig14Graph)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CloneLayeredGraph)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->Complexity();

BENCHMARK(BM_InterpretIslands)
  ->Arg(100)
  ->Arg(200)
  ->Arg(500)
  ->Arg(1000)
  ->Unit(benchmark::kMillisecond)
  ->Complexity();

BENCHMARK(BM_Interpret)
  ->Arg(100)
  ->Arg(200)
  ->Arg(500)
  ->Arg(1000)
  ->Unit(benchmark::kMillisecond)
  ->Complexity();

BENCHMARK_MAIN();
