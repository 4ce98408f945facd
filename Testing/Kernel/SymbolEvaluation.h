// A recognizer measured on a generated corpus (SymbolCorpus.h): the type
// accuracy and its confusion matrix, the dip-strikes' dip direction within
// 10 degrees, the faults' hanging wall, and the share of scribbles taken
// for a symbol.
#pragma once

#include "SymbolCorpus.h"
#include "SymbolRecognizer.h"

#include <array>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <random>
#include <string>

namespace geosketch
{
namespace corpus
{
struct Evaluation
{
  static constexpr int Types = 7;
  /// confusion[truth][answer]; answer Types: unrecognized.
  std::array<std::array<int, Types + 1>, Types> confusion{};
  int symbols = 0, right = 0;
  int dipStrikes = 0, dipWithin10 = 0;
  int faults = 0, hangingWallRight = 0, faultsRightWithHangingWall = 0;
  int scribbles = 0, scribblesTaken = 0;

  double accuracy() const { return symbols ? double(right) / symbols : 0.0; }
  double dipShare() const { return dipStrikes ? double(dipWithin10) / dipStrikes : 0.0; }
  double hangingWallShare() const { return faults ? double(hangingWallRight) / faults : 0.0; }
  double falsePositives() const { return scribbles ? double(scribblesTaken) / scribbles : 0.0; }
};

inline int typeIndex(StructureType t)
{
  const auto& types = allTypes();
  return static_cast<int>(std::find(types.begin(), types.end(), t) - types.begin());
}

/// `perType` symbols of each type and `scribbles` scribbles from `seed`.
inline Evaluation evaluate(const SymbolRecognizer& recognizer, unsigned seed, int perType, int scribbles)
{
  Evaluation e;
  std::mt19937 rng(seed);
  for (int k = 0; k < perType; ++k)
    for (StructureType type : allTypes())
    {
      const DrawnSymbol s = drawSymbol(type, rng);
      const RecognizedSymbol r = recognizer.recognize(s.fixedPart, s.base.empty() ? nullptr : &s.base);
      const int truth = typeIndex(type), answer = r.recognized ? typeIndex(r.type) : Evaluation::Types;
      ++e.confusion[static_cast<std::size_t>(truth)][static_cast<std::size_t>(answer)];
      ++e.symbols;
      const bool right = answer == truth;
      e.right += right;
      if (type == StructureType::DipStrike)
      {
        ++e.dipStrikes;
        const double error = std::abs(std::remainder(r.dipDirection - s.dipDirection, 360.0));
        e.dipWithin10 += right && error <= 10.0;
      }
      if (isFault(type))
      {
        ++e.faults;
        e.hangingWallRight += right && r.hangingWall == s.hangingWall;
      }
    }
  for (int k = 0; k < scribbles; ++k)
  {
    const DrawnSymbol s = drawScribble(rng);
    const RecognizedSymbol r = recognizer.recognize(s.fixedPart, s.base.empty() ? nullptr : &s.base);
    ++e.scribbles;
    e.scribblesTaken += r.recognized;
  }
  return e;
}

inline void printEvaluation(std::ostream& out, const std::string& name, const Evaluation& e)
{
  static const char* names[] = { "dip-strike", "anticline", "syncline", "dome", "basin", "normal-fault", "reverse-fault",
    "unrecognized" };
  out << name << ": type accuracy " << std::fixed << std::setprecision(1) << 100.0 * e.accuracy() << "% of " << e.symbols
      << ", dip direction within 10 deg " << 100.0 * e.dipShare() << "% of " << e.dipStrikes
      << ", right type and hanging wall " << 100.0 * e.hangingWallShare() << "% of " << e.faults
      << " faults, scribbles taken for a symbol " << 100.0 * e.falsePositives() << "% of " << e.scribbles << "\n";
  out << std::setw(14) << "truth \\ read";
  for (const char* n : names)
    out << std::setw(14) << n;
  out << "\n";
  for (int t = 0; t < Evaluation::Types; ++t)
  {
    out << std::setw(14) << names[t];
    for (int a = 0; a <= Evaluation::Types; ++a)
      out << std::setw(14) << e.confusion[static_cast<std::size_t>(t)][static_cast<std::size_t>(a)];
    out << "\n";
  }
}
}
}
