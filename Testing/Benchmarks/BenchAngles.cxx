// Reading one handwritten angle (HandwrittenAngle.h): from the `angle` pen's
// strokes (render, normalise, Tesseract with the digits model) and from a
// scanned-looking image, over held-out numbers 0-90 of MNIST digits
// (Testing/Data/mnist-heldout.png). The time per angle is the benchmark's
// time per iteration; the share read exactly is the counter `exact`.
#include "DigitCorpus.h"
#include "HandwrittenAngle.h"

#include <benchmark/benchmark.h>

using namespace geosketch;
using namespace geosketch::angles;

namespace
{
const DigitSamples& atlas()
{
  static const DigitSamples samples = readDigitAtlas(GEOSKETCH_TESTING_DATA_DIR "/mnist-heldout.png");
  return samples;
}

const std::vector<HeldOutNumber>& numbers()
{
  static const std::vector<HeldOutNumber> all = heldOutNumbers(atlas(), 1);
  return all;
}

void BM_ReadAngleFromStrokes(benchmark::State& state)
{
  std::vector<std::vector<Polyline2>> strokes;
  for (const HeldOutNumber& n : numbers())
  {
    std::vector<std::vector<Polyline2>> traced;
    for (const DigitBitmap* d : n.digits)
      traced.push_back(traceDigit(*d));
    strokes.push_back(composeNumberStrokes(traced, n.hand));
  }
  readHandwrittenAngle(strokes[0]); // the model loaded once, outside the timing
  size_t i = 0, right = 0, done = 0;
  for (auto _ : state)
  {
    const AngleReading r = readHandwrittenAngle(strokes[i]);
    right += r.value == numbers()[i].value;
    ++done;
    i = (i + 1) % strokes.size();
  }
  state.counters["exact"] = double(right) / std::max<size_t>(done, 1);
}
BENCHMARK(BM_ReadAngleFromStrokes)->Unit(benchmark::kMillisecond);

void BM_ReadAngleFromImage(benchmark::State& state)
{
  std::vector<GrayImage> scans;
  for (const HeldOutNumber& n : numbers())
    scans.push_back(composeNumberScan(n.digits, n.scanGap, 0));
  readAngleImage(scans[0].pixels, scans[0].width, scans[0].height);
  size_t i = 0, right = 0, done = 0;
  for (auto _ : state)
  {
    const AngleReading r = readAngleImage(scans[i].pixels, scans[i].width, scans[i].height);
    right += r.value == numbers()[i].value;
    ++done;
    i = (i + 1) % scans.size();
  }
  state.counters["exact"] = double(right) / std::max<size_t>(done, 1);
}
BENCHMARK(BM_ReadAngleFromImage)->Unit(benchmark::kMillisecond);
}

BENCHMARK_MAIN();
