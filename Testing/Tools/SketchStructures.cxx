// A map document's typed structures drawn by hand instead: each structure
// as its symbol (SymbolDrawings.h symbolStrokes, with a pen's wobble and
// jitter, SymbolCorpus.h), its own group of strokes, and where it needs a
// dip the number written after it with the `angle` pen in real handwritten
// digits (the held-out MNIST samples of Testing/Data/mnist-heldout.png,
// traced into pen strokes, DigitCorpus.h). Used to make the maps of
// Data/maps/drawn from those of Data/maps:
//
//   SketchStructures MAP.json OUT.json HELDOUT_ATLAS.png [SEED]
//
// A number is written with the first samples (from the seed on) that the
// angle reader reads back as that number, so that the drawn map stands for
// the typed one; the tool says how many it passed over.
#include "DigitCorpus.h"
#include "HandwrittenAngle.h"
#include "MapDocumentIO.h"
#include "SymbolCorpus.h"
#include "SymbolDrawings.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>

using namespace geosketch;

namespace
{
Stroke strokeOf(Pen pen, const Polyline2& points, long long group)
{
  Stroke s;
  s.pen = pen;
  s.group = group;
  for (const Point2& p : points)
    s.points.emplace_back(std::round(p.x() * 100.0) / 100.0, std::round(p.y() * 100.0) / 100.0);
  return s;
}

/// The digits of `value` written at `at` (their lower left), `height` map
/// units high, from samples `sample`, `sample` + 1, ... of each digit.
std::vector<Polyline2> writeNumber(int value, const angles::DigitSamples& atlas, int sample, const Point2& at, double height)
{
  const std::string text = std::to_string(value);
  std::vector<std::vector<Polyline2>> digits;
  for (std::size_t k = 0; k < text.size(); ++k)
  {
    const auto& samples = atlas[static_cast<std::size_t>(text[k] - '0')];
    digits.push_back(angles::traceDigit(samples[static_cast<std::size_t>(sample + static_cast<int>(k)) % samples.size()]));
  }
  std::vector<Polyline2> strokes = angles::composeNumberStrokes(digits, angles::Handwriting());
  // (Traced in bitmap pixels, 28 a digit: scaled to the map.)
  const double scale = height / angles::kDigitSize;
  for (Polyline2& line : strokes)
    for (Point2& p : line)
      p = at + scale * p;
  return strokes;
}
}

int main(int argc, char** argv)
{
  if (argc < 4)
  {
    std::cerr << "usage: SketchStructures MAP.json OUT.json HELDOUT_ATLAS.png [SEED]\n";
    return 2;
  }
  try
  {
    MapDocument doc = readMapDocument(argv[1]);
    const angles::DigitSamples atlas = angles::readDigitAtlas(argv[3]);
    const unsigned seed = argc > 4 ? static_cast<unsigned>(std::atoi(argv[4])) : 1u;
    std::mt19937 rng(seed);
    const Box2& bounds = doc.map.bounds;
    const double width = bounds.xmax - bounds.xmin;
    const double size = 0.06 * width, digitHeight = 0.03 * width;
    long long group = 0;
    for (const Stroke& s : doc.strokes)
      if (s.group)
        group = std::max(group, *s.group + 1);
    int sample = static_cast<int>(seed * 37 % 400);
    for (const Structure& st : doc.structures)
    {
      const SymbolStrokes drawn = symbolStrokes(st, size);
      std::vector<Stroke> mine;
      for (const Polyline2& p : drawn.fixedPart)
        mine.push_back(strokeOf(Pen::Symbol, corpus::handDrawn(p, size / 40.0, 0.008 * size, 0.003 * size, rng), group));
      if (!drawn.base.empty())
        mine.push_back(strokeOf(Pen::Base, corpus::handDrawn(drawn.base, width / 100.0, 0.002 * width, 0.0005 * width, rng), group));
      std::shuffle(mine.begin(), mine.end(), rng);
      if (symbolNeedsDip(st.type))
      {
        // The number beside the symbol: right of and above its fixed part.
        double xmax = -1e300, ymax = -1e300;
        for (const Polyline2& p : drawn.fixedPart)
          for (const Point2& q : p)
            xmax = std::max(xmax, q.x()), ymax = std::max(ymax, q.y());
        const int dip = static_cast<int>(std::lround(st.dip));
        int passed = 0;
        std::vector<Polyline2> number;
        for (;; ++passed, sample += 2)
        {
          number = writeNumber(dip, atlas, sample, Point2(xmax + 0.2 * size, ymax - digitHeight), digitHeight);
          const AngleReading r = readHandwrittenAngle(number);
          if (r.value && *r.value == dip)
            break;
          if (passed > 50)
            throw std::runtime_error("no samples read back as " + std::to_string(dip));
        }
        sample += 2;
        if (passed)
          std::cerr << argv[1] << ": " << dip << ": passed over " << passed << " writing(s) that read otherwise\n";
        for (const Polyline2& p : number)
          mine.push_back(strokeOf(Pen::Angle, p, group));
        for (Stroke& s : mine)
          if (s.pen == Pen::Angle)
            s.group.reset();
      }
      doc.strokes.insert(doc.strokes.end(), mine.begin(), mine.end());
      ++group;
    }
    doc.structures.clear();
    writeMapDocument(doc, argv[2]);
  }
  catch (const std::exception& e)
  {
    std::cerr << "SketchStructures: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
