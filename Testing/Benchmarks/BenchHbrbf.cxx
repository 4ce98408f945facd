// HBRBF: solve and evaluate for N value constraints (and N/10 gradients)
// scattered in a 1000 x 1000 x 400 box, and evaluation throughput.
#include "Hbrbf.h"

#include <benchmark/benchmark.h>

#include <random>

using namespace geosketch;

namespace
{
const Box3 Box{ Point3(0, 0, -400), Point3(1000, 1000, 0) };

void constraints(int n, std::vector<ValueConstraint>& values, std::vector<GradientConstraint>& gradients)
{
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  values.clear();
  gradients.clear();
  for (int i = 0; i < n; ++i)
  {
    const Point3 p(1000 * u(rng), 1000 * u(rng), -400 * u(rng));
    values.push_back({ p, std::floor(4 * u(rng)) });
  }
  for (int j = 0; j < std::max(1, n / 10); ++j)
    gradients.push_back({ Point3(1000 * u(rng), 1000 * u(rng), -400 * u(rng)),
      Eigen::Vector3d(0.2 * u(rng), 0.2 * u(rng), 1.0) });
}

void BM_HbrbfSolve(benchmark::State& state)
{
  std::vector<ValueConstraint> values;
  std::vector<GradientConstraint> gradients;
  constraints(static_cast<int>(state.range(0)), values, gradients);
  HbrbfReport report;
  for (auto _ : state)
    benchmark::DoNotOptimize(Hbrbf::solve(values, gradients, Box, 1e-9, &report));
  state.counters["residual"] = report.maxValueResidual;
  state.counters["rcond"] = report.reciprocalCondition;
  state.SetComplexityN(state.range(0));
}

void BM_HbrbfEvaluate(benchmark::State& state)
{
  std::vector<ValueConstraint> values;
  std::vector<GradientConstraint> gradients;
  constraints(static_cast<int>(state.range(0)), values, gradients);
  const Hbrbf f = Hbrbf::solve(values, gradients, Box);
  std::vector<Point3> points;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 10000; ++k)
    points.emplace_back(1000 * u(rng), 1000 * u(rng), -400 * u(rng));
  std::vector<double> out(points.size());
  for (auto _ : state)
    f.evaluate(points.data(), points.size(), out.data());
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(points.size()));
}
}

BENCHMARK(BM_HbrbfSolve)->Arg(100)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond)->Complexity();
BENCHMARK(BM_HbrbfEvaluate)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
