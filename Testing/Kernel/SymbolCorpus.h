// Hand-drawn-like map symbols for measuring the recognizer: each one of the
// seven canonical drawings (SymbolDrawings.h) in a random way of drawing it
// (arrowheads of one or two strokes or with the shaft, barbs of 20-40
// degrees, inward arrows' shafts across or in halves, two or three teeth,
// open or closed, the ball with the bar or apart), at a random place,
// rotation and size, every stroke resampled as a pen gives points, bent by a
// slow wobble, jittered point by point, the strokes in a random order and
// each drawn either way; a base stroke (folds, faults) as a gentle curve of
// two to four symbol sizes through the symbol, drawn either way. And
// scribbles: strokes that are no symbol. Seeded: the same corpus for the
// same seed.
#pragma once

#include "SymbolDrawings.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace geosketch
{
namespace corpus
{
struct DrawnSymbol
{
  StructureType type = StructureType::DipStrike;
  std::vector<Polyline2> fixedPart;
  Polyline2 base;             // empty without a base stroke
  double dipDirection = 0;    // dip-strike: the tick's azimuth (degrees)
  Side hangingWall = Side::Unspecified; // faults, of the base stroke's direction
  Point2 at = Point2::Zero(); // the local origin on the map
  double size = 1;            // L, map units
};

constexpr double Pi = 3.14159265358979323846;

inline const std::vector<StructureType>& allTypes()
{
  static const std::vector<StructureType> types = { StructureType::DipStrike, StructureType::Anticline,
    StructureType::Syncline, StructureType::Dome, StructureType::Basin, StructureType::NormalFault,
    StructureType::ReverseFault };
  return types;
}

/// A stroke as a hand gives it: points every `step` along it (its corners
/// kept), bent by a smooth wobble of `wobble` and jittered by `jitter`.
inline Polyline2 handDrawn(const Polyline2& stroke, double step, double wobble, double jitter, std::mt19937& rng)
{
  std::normal_distribution<double> noise(0.0, jitter);
  std::uniform_real_distribution<double> phase(0.0, 2 * Pi), frequency(0.5, 2.0);
  const double p1 = phase(rng), p2 = phase(rng), f1 = frequency(rng), f2 = frequency(rng);
  Polyline2 dense;
  double along = 0;
  for (std::size_t i = 0; i + 1 < stroke.size(); ++i)
  {
    const Point2 a = stroke[i], b = stroke[i + 1];
    const double l = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(l / step)));
    for (int k = 0; k < n; ++k)
    {
      const double t = double(k) / n;
      const Point2 p = a + t * (b - a);
      const double s = (along + t * l) / step;
      // (The wobble across and along the stroke, slow against the points.)
      dense.emplace_back(p + wobble * Point2(std::sin(f1 * s * 0.3 + p1), std::sin(f2 * s * 0.3 + p2)) +
        Point2(noise(rng), noise(rng)));
    }
    along += l;
  }
  dense.emplace_back(stroke.back() + Point2(noise(rng), noise(rng)));
  return dense;
}

/// One symbol of `type` drawn at random (see above).
inline DrawnSymbol drawSymbol(StructureType type, std::mt19937& rng)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto chance = [&](double p) { return unit(rng) < p; };
  SymbolStyle style;
  const double r = unit(rng);
  style.arrowhead = r < 0.4 ? SymbolStyle::Arrowhead::OneStroke : r < 0.75 ? SymbolStyle::Arrowhead::TwoStrokes
                                                                          : SymbolStyle::Arrowhead::WithShaft;
  style.barbAngle = 20.0 + 20.0 * unit(rng);
  style.barbLength = 0.15 + 0.1 * unit(rng);
  style.teeth = chance(0.5) ? 2 : 3;
  style.closedTeeth = chance(0.5);
  style.splitShaft = chance(0.5);
  style.ballApart = chance(0.5);
  DrawnSymbol out;
  out.type = type;
  out.size = 20.0 + 180.0 * unit(rng);
  const double L = out.size;
  const double theta = 2 * Pi * unit(rng);
  const Point2 centre(1000.0 * unit(rng), 1000.0 * unit(rng));
  const Eigen::Rotation2Dd rotation(theta);
  auto place = [&](const Point2& local) -> Point2 { return centre + rotation * (L * local); };
  const double step = L / 40.0, wobble = 0.012 * L, jitter = 0.004 * L;
  std::vector<Polyline2> strokes;
  for (const Polyline2& s : symbolFixedPart(type, style))
  {
    Polyline2 placed;
    for (const Point2& p : s)
      placed.push_back(place(p));
    if (chance(0.5))
      std::reverse(placed.begin(), placed.end());
    strokes.push_back(handDrawn(placed, step, wobble, jitter, rng));
  }
  std::shuffle(strokes.begin(), strokes.end(), rng);
  out.fixedPart = strokes;
  out.at = centre;
  const Point2 up = rotation * Point2(0, 1);
  out.dipDirection = std::fmod(std::atan2(up.x(), up.y()) * 180.0 / Pi + 360.0, 360.0);
  if (symbolHasBaseStroke(type))
  {
    // A gentle curve along local x through the origin (a bend of at most
    // a fifth of its half-length), drawn either way.
    const double half = 1.0 + unit(rng), bend = (unit(rng) - 0.5) * 0.4 * half;
    Polyline2 base;
    for (int i = 0; i <= 20; ++i)
    {
      const double x = -half + 2 * half * i / 20.0;
      base.push_back(place(Point2(x, bend * (x * x) / (half * half))));
    }
    const bool reversed = chance(0.5);
    if (reversed)
      std::reverse(base.begin(), base.end());
    out.base = handDrawn(base, step * 2, wobble, jitter, rng);
    // The hanging wall is local +y: left of a trace drawn toward +x.
    if (isFault(type))
      out.hangingWall = reversed ? Side::Right : Side::Left;
  }
  return out;
}

/// A scribble: one to three random smooth strokes of about `size`, with a
/// base stroke across them half of the time.
inline DrawnSymbol drawScribble(std::mt19937& rng)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  DrawnSymbol out;
  out.size = 20.0 + 180.0 * unit(rng);
  const double L = out.size;
  const Point2 centre(1000.0 * unit(rng), 1000.0 * unit(rng));
  const int strokes = 1 + static_cast<int>(unit(rng) * 3);
  for (int s = 0; s < strokes; ++s)
  {
    // A random walk of a few turns, smoothed.
    Polyline2 walk{ centre + L * Point2(unit(rng) - 0.5, unit(rng) - 0.5) };
    double heading = 2 * Pi * unit(rng);
    const int turns = 3 + static_cast<int>(unit(rng) * 6);
    for (int k = 0; k < turns; ++k)
    {
      heading += (unit(rng) - 0.5) * 2.5;
      walk.push_back(walk.back() + 0.3 * L * (0.5 + unit(rng)) * Point2(std::cos(heading), std::sin(heading)));
    }
    out.fixedPart.push_back(handDrawn(walk, L / 40.0, 0.012 * L, 0.004 * L, rng));
  }
  if (unit(rng) < 0.5)
  {
    const double theta = 2 * Pi * unit(rng);
    const Point2 d(std::cos(theta), std::sin(theta));
    out.base = handDrawn({ centre - 1.5 * L * d, centre + 1.5 * L * d }, L / 20.0, 0.012 * L, 0.004 * L, rng);
  }
  return out;
}
}
}
