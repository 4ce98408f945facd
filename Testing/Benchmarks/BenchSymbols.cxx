// Recognition of one map symbol from its strokes (SymbolRecognizer.h): the
// time per symbol over a generated corpus of hand-drawn-like symbols of the
// seven kinds (SymbolCorpus.h), for the paper's recognizer and GeoSketch's
// (the time per symbol is 1 / items_per_second),
// and their type accuracy on it as a counter.
#include "SymbolCorpus.h"
#include "SymbolRecognizer.h"

#include <benchmark/benchmark.h>

using namespace geosketch;

namespace
{
const std::vector<corpus::DrawnSymbol>& symbols()
{
  static const std::vector<corpus::DrawnSymbol> drawn = []()
  {
    std::vector<corpus::DrawnSymbol> out;
    std::mt19937 rng(7);
    for (int k = 0; k < 50; ++k)
      for (StructureType type : corpus::allTypes())
        out.push_back(corpus::drawSymbol(type, rng));
    return out;
  }();
  return drawn;
}

void recognizeAll(benchmark::State& state, const SymbolRecognizer& recognizer)
{
  const auto& drawn = symbols();
  std::size_t right = 0, done = 0;
  for (auto _ : state)
    for (const corpus::DrawnSymbol& s : drawn)
    {
      const RecognizedSymbol r = recognizer.recognize(s.fixedPart, s.base.empty() ? nullptr : &s.base);
      right += r.recognized && r.type == s.type;
      ++done;
      benchmark::DoNotOptimize(r.score);
    }
  state.SetItemsProcessed(static_cast<std::int64_t>(done));
  state.counters["accuracy"] = done ? double(right) / double(done) : 0.0;
}

void BM_RecognizePaper(benchmark::State& state)
{
  recognizeAll(state, SymbolRecognizer::paper());
}
void BM_RecognizeStandard(benchmark::State& state)
{
  recognizeAll(state, SymbolRecognizer::standard());
}
}

BENCHMARK(BM_RecognizePaper)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RecognizeStandard)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
