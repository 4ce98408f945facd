// The geologic model: a series solved and evaluated for 100, 1,000 and
// 5,000 constraints (points on four gently folded surfaces whose values the
// solve chooses, plus one orientation per 20 points), evaluation throughput
// on 1 and 2 threads, and the Hamersley map2loop data (12 units, 6 faults)
// built and evaluated on a 200 x 200 x 72 grid.
#include "GeologicModel.h"
#include "LoopImport.h"
#include "MapInterpretation.h"

#include <vtkSMPTools.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

using namespace geosketch;

namespace
{
/// A map document with `n` contact observations on four folded surfaces
/// of one series (A < B < C < D < E) and n / 20 orientations.
MapDocument foldedSeries(int n)
{
  MapDocument doc;
  doc.map.bounds = { 0, 0, 1000, 1000 };
  doc.map.top = 0;
  doc.map.bottom = -400;
  doc.map.baseRock = "A";
  doc.column.push_back({ "s", { "A", "B", "C", "D", "E" }, std::nullopt });
  auto surface = [](double x, double y, int k)
  { return -320 + 70 * k + 40 * std::sin(x / 180.0) * std::cos(y / 260.0); };
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < n; ++i)
  {
    const int k = i % 4;
    const double x = 1000 * u(rng), y = 1000 * u(rng);
    doc.contactObservations.push_back({ Point3(x, y, surface(x, y, k)), std::string(1, char('B' + k)) });
  }
  for (int j = 0; j < std::max(2, n / 20); ++j)
  {
    const int k = j % 4;
    const double x = 1000 * u(rng), y = 1000 * u(rng), h = 1e-3;
    const Eigen::Vector3d g(-(surface(x + h, y, k) - surface(x - h, y, k)) / (2 * h),
      -(surface(x, y + h, k) - surface(x, y - h, k)) / (2 * h), 1.0);
    const Eigen::Vector3d nrm = g.normalized();
    OrientationObservation o;
    o.position = Point3(x, y, surface(x, y, k));
    o.dip = std::acos(nrm.z()) * 180 / M_PI;
    o.dipDirection = std::fmod(std::atan2(nrm.x(), nrm.y()) * 180 / M_PI + 360, 360);
    o.rock = std::string(1, char('B' + k));
    doc.orientationObservations.push_back(o);
  }
  return doc;
}

std::vector<Point3> gridPoints(const Box3& box, int nx, int ny, int nz)
{
  std::vector<Point3> p;
  p.reserve(static_cast<std::size_t>(nx) * ny * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        p.emplace_back(box.min.x() + (i + 0.5) * (box.max.x() - box.min.x()) / nx,
          box.min.y() + (j + 0.5) * (box.max.y() - box.min.y()) / ny,
          box.min.z() + (k + 0.5) * (box.max.z() - box.min.z()) / nz);
  return p;
}

void classifyParallel(const GeologicModel& model, const std::vector<Point3>& points, std::vector<int>& rocks)
{
  rocks.resize(points.size());
  vtkSMPTools::For(0, static_cast<vtkIdType>(points.size()), 1024,
    [&](vtkIdType b, vtkIdType e) { model.classify(points.data() + b, static_cast<std::size_t>(e - b), rocks.data() + b); });
}

void BM_SeriesSolve(benchmark::State& state)
{
  const MapDocument doc = foldedSeries(static_cast<int>(state.range(0)));
  const MapInterpretation in = interpretMap(doc);
  GeologicModelOptions options;
  options.denseLimit = state.range(1) ? 1 << 30 : options.denseLimit;
  GeologicModelReport report;
  for (auto _ : state)
    benchmark::DoNotOptimize(GeologicModel::build(doc, in, &report, options));
  const auto& s = report.series.at(0);
  state.counters["constraints"] = double(s.contactPoints + s.gradients);
  state.counters["centres"] = double(s.solve.valueCentres + s.solve.gradientCentres);
  state.counters["unknowns"] = double(s.solve.valueCentres + 3 * s.solve.gradientCentres);
  state.counters["residual"] = s.solve.maxValueResidual;
  state.SetComplexityN(state.range(0));
}

void BM_SeriesEvaluate(benchmark::State& state)
{
  const MapDocument doc = foldedSeries(static_cast<int>(state.range(0)));
  const MapInterpretation in = interpretMap(doc);
  const GeologicModel model = GeologicModel::build(doc, in);
  const std::vector<Point3> points = gridPoints(model.box(), 40, 40, 16);
  std::vector<int> rocks(points.size());
  for (auto _ : state)
    model.classify(points.data(), points.size(), rocks.data());
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(points.size()));
}

void BM_EvaluateThreads(benchmark::State& state)
{
  vtkSMPTools::Initialize(static_cast<int>(state.range(0)));
  const MapDocument doc = foldedSeries(1000);
  const MapInterpretation in = interpretMap(doc);
  const GeologicModel model = GeologicModel::build(doc, in);
  const std::vector<Point3> points = gridPoints(model.box(), 100, 100, 20);
  std::vector<int> rocks;
  for (auto _ : state)
    classifyParallel(model, points, rocks);
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(points.size()));
  state.counters["threads"] = vtkSMPTools::GetEstimatedNumberOfThreads();
}

const std::string Hamersley = GEOSKETCH_SHARED_DIR "/data/peers/loopstructural_geological_map";

void BM_HamersleyBuild(benchmark::State& state)
{
  const MapDocument doc = importLoop(Hamersley, true);
  GeologicModelReport report;
  for (auto _ : state)
  {
    const MapInterpretation in = interpretMap(doc);
    benchmark::DoNotOptimize(GeologicModel::build(doc, in, &report));
  }
  state.counters["faults"] = double(report.faults.size());
  state.counters["constraints"] = double(report.series.at(0).contactPoints + report.series.at(0).gradients);
}

void BM_HamersleyGrid(benchmark::State& state)
{
  vtkSMPTools::Initialize(2);
  const MapDocument doc = importLoop(Hamersley, true);
  const MapInterpretation in = interpretMap(doc);
  const GeologicModel model = GeologicModel::build(doc, in);
  const std::vector<Point3> points = gridPoints(model.box(), 200, 200, 72);
  std::vector<int> rocks;
  for (auto _ : state)
    classifyParallel(model, points, rocks);
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(points.size()));
}
}

// Second argument 1: force the dense solve (no greedy centre selection).
BENCHMARK(BM_SeriesSolve)->Args({ 100, 0 })->Args({ 1000, 0 })->Args({ 5000, 0 })->Args({ 5000, 1 })
  ->Args({ 20000, 0 })->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_SeriesEvaluate)->Arg(100)->Arg(1000)->Arg(5000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EvaluateThreads)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_HamersleyBuild)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HamersleyGrid)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

BENCHMARK_MAIN();
