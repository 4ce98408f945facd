// Probes of a geologic model for tests: the elevation of a rock's base
// along a vertical line, and a model built from a document in one call.
#pragma once

#include "GeologicModel.h"
#include "MapDocumentIO.h"
#include "MapInterpretation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace geosketch::testing
{
struct BuiltModel
{
  MapDocument document;
  MapInterpretation interpretation;
  GeologicModelReport report;
  GeologicModel model;
};

inline BuiltModel buildModel(const MapDocument& doc)
{
  BuiltModel m;
  m.document = doc;
  m.interpretation = interpretMap(doc);
  m.model = GeologicModel::build(doc, m.interpretation, &m.report);
  return m;
}

/// The planar dip of the rock-solid tests: contact B over A through
/// x = 500 on the map surface (z = 0), dipping 30 degrees east, in a
/// 1000 x 1000 x 400 box.
inline BuiltModel planarDipModel()
{
  return buildModel(parseMapDocument(R"({"format": "geosketch-map/1",
    "map": {"bounds": [0, 0, 1000, 1000], "top": 0, "bottom": -400, "base_rock": "A"},
    "strokes": [{"pen": "contact", "rock": "B", "side": "right", "points": [[500, -50], [500, 1050]]}],
    "structures": [{"type": "dip-strike", "at": [300, 500], "dip": 30, "dip_direction": 90}]})", "planar.json"));
}

inline std::string rockName(const GeologicModel& model, const Point3& p)
{
  const int r = model.rockAt(p);
  if (r == GeologicModel::Outside)
    return "-";
  if (r == GeologicModel::Undecided)
    return "?";
  return model.rockNames()[static_cast<std::size_t>(r)];
}

/// Whether the rock at p is `rock` or younger (same series and at least as
/// young, or a younger series).
inline bool atOrAbove(const GeologicModel& model, const Point3& p, int rock)
{
  const int r = model.rockAt(p);
  if (r < 0)
    return false;
  const auto& order = model.seriesByAge();
  auto rank = [&](int s) { return std::find(order.begin(), order.end(), s) - order.begin(); };
  const int sr = model.seriesOfRock(r), sR = model.seriesOfRock(rock);
  if (sr == sR)
    return model.ageOfRock(r) >= model.ageOfRock(rock);
  return rank(sr) > rank(sR);
}

/// The elevation of the base of `rock` on the vertical through (x, y): the
/// lowest z from which the rock or a younger one lies above (scan, then
/// bisection to 1e-6 of the height). NaN when the line never reaches it.
inline double baseElevation(const GeologicModel& model, double x, double y, const std::string& rockName)
{
  const int rock = model.rockIndex(rockName);
  if (rock < 0)
    return std::nan("");
  const double lo = model.box().min.z(), hi = model.box().max.z();
  const int steps = 400;
  double prev = lo;
  bool prevAbove = atOrAbove(model, Point3(x, y, lo), rock);
  if (prevAbove)
    return lo;
  for (int k = 1; k <= steps; ++k)
  {
    const double z = lo + (hi - lo) * k / steps;
    if (atOrAbove(model, Point3(x, y, z), rock))
    {
      double a = prev, b = z;
      while (b - a > 1e-6 * (hi - lo))
      {
        const double m = 0.5 * (a + b);
        (atOrAbove(model, Point3(x, y, m), rock) ? b : a) = m;
      }
      return 0.5 * (a + b);
    }
    prev = z;
  }
  return std::nan("");
}
}
