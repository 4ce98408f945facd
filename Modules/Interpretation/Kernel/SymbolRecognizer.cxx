#include "SymbolRecognizer.h"

#include "PolylineFilters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace geosketch
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr StructureType AllTypes[] = { StructureType::DipStrike, StructureType::Anticline, StructureType::Syncline,
  StructureType::Dome, StructureType::Basin, StructureType::NormalFault, StructureType::ReverseFault };

SymbolTemplate makeTemplate(StructureType type, const SymbolStyle& style, const std::string& variant, const SymbolFeatureOptions& options)
{
  SymbolTemplate t;
  t.type = type;
  t.variant = variant;
  const std::vector<Polyline2> fixed = symbolFixedPart(type, style);
  const Polyline2 base = symbolBaseStroke(type);
  t.features = symbolFeatures(fixed, base.empty() ? nullptr : &base, options);
  const SymbolFeatures& f = t.features;
  t.up = Point2(f.axis.y(), f.normal.y());
  t.along = Point2(f.axis.x(), f.normal.x());
  t.origin = toSymbolFrame(f, Point2::Zero());
  return t;
}

std::string styleName(const SymbolStyle& s, StructureType type)
{
  std::string name;
  if (type == StructureType::ReverseFault)
    return std::to_string(s.teeth) + (s.closedTeeth ? " closed teeth" : " open teeth");
  if (type == StructureType::DipStrike || type == StructureType::NormalFault)
    return "canonical";
  name = "barbs " + std::to_string(static_cast<int>(std::lround(s.barbAngle)));
  if (s.splitShaft)
    name += ", shaft in halves";
  return name;
}

/// The side of polyline `trace` (of its direction) that point p is on,
/// from its nearest segment.
Side sideOfTrace(const Polyline2& trace, const Point2& p)
{
  const std::size_t i = nearestSegment(trace, p);
  if (i >= trace.size())
    return Side::Unspecified;
  const Point2 d = trace[i + 1] - trace[i], q = p - trace[i];
  const double cross = d.x() * q.y() - d.y() * q.x();
  return cross > 0 ? Side::Left : cross < 0 ? Side::Right : Side::Unspecified;
}
}

SymbolRecognizer::SymbolRecognizer(
  std::vector<SymbolTemplate> templates, SymbolFeatureOptions options, bool kindsApart, double inkThreshold)
  : Templates(std::move(templates))
  , Options(options)
  , KindsApart(kindsApart)
  , InkThreshold(inkThreshold)
{
}

const SymbolRecognizer& SymbolRecognizer::paper()
{
  static const SymbolRecognizer recognizer = []()
  {
    std::vector<SymbolTemplate> templates;
    for (StructureType type : AllTypes)
      templates.push_back(makeTemplate(type, SymbolStyle(), "canonical", {}));
    return SymbolRecognizer(std::move(templates), {}, false, 0.0);
  }();
  return recognizer;
}

const SymbolRecognizer& SymbolRecognizer::standard()
{
  static const SymbolRecognizer recognizer = []()
  {
    SymbolFeatureOptions options;
    options.alignIsotropicToStrokes = true;
    options.acrossProfile = true;
    std::vector<SymbolTemplate> templates;
    for (StructureType type : AllTypes)
    {
      std::vector<SymbolStyle> styles;
      switch (type)
      {
        case StructureType::DipStrike:
        case StructureType::NormalFault:
          styles.emplace_back();
          break;
        case StructureType::ReverseFault:
          for (int teeth : { 2, 3 })
            for (bool closed : { true, false })
            {
              SymbolStyle s;
              s.teeth = teeth;
              s.closedTeeth = closed;
              styles.push_back(s);
            }
          break;
        default:
          for (double angle : { 22.0, 30.0, 38.0 })
            for (bool split : { false, true })
            {
              if (split && (type == StructureType::Anticline || type == StructureType::Dome))
                continue; // (outward arrows have no halves to draw apart)
              SymbolStyle s;
              s.barbAngle = angle;
              s.splitShaft = split;
              styles.push_back(s);
            }
      }
      for (const SymbolStyle& s : styles)
        templates.push_back(makeTemplate(type, s, styleName(s, type), options));
    }
    return SymbolRecognizer(std::move(templates), options, true, InkAcceptance);
  }();
  return recognizer;
}

double SymbolRecognizer::distance(const SymbolFeatures& v, const SymbolFeatures& t)
{
  double profile = 0;
  for (std::size_t b = 0; b < v.profile.size(); ++b)
    profile += (t.profile[b] - v.profile[b]) * (t.profile[b] - v.profile[b]) +
      (t.acrossProfile[b] - v.acrossProfile[b]) * (t.acrossProfile[b] - v.acrossProfile[b]);
  const double ratio = (t.ratio - v.ratio) * (t.ratio - v.ratio);
  const double crossings = (t.crossings - v.crossings).squaredNorm() + 3.0 * std::abs(t.crossingCount - v.crossingCount);
  return 0.273 * profile + 0.273 * ratio + 0.454 * crossings;
}

RecognizedSymbol SymbolRecognizer::recognize(const std::vector<Polyline2>& fixedPart, const Polyline2* base) const
{
  const bool hasBase = base && base->size() >= 2;
  const SymbolFeatures f = symbolFeatures(fixedPart, hasBase ? base : nullptr, Options);
  RecognizedSymbol out;
  std::map<StructureType, double> bestOfType;
  const SymbolTemplate* best = nullptr;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (const SymbolTemplate& t : Templates)
  {
    if (KindsApart && symbolHasBaseStroke(t.type) != hasBase)
      continue;
    const double d = distance(f, t.features);
    auto [it, fresh] = bestOfType.emplace(t.type, d);
    if (!fresh)
      it->second = std::min(it->second, d);
    if (d < bestDistance)
      bestDistance = d, best = &t;
  }
  for (const auto& [type, d] : bestOfType)
    out.candidates.push_back({ type, d });
  std::sort(out.candidates.begin(), out.candidates.end(),
    [](const SymbolCandidate& a, const SymbolCandidate& b) { return a.distance < b.distance; });
  if (!best)
    return out;
  out.type = best->type;
  out.score = bestDistance;
  out.variant = best->variant;
  if (InkThreshold > 0)
  {
    // (Accepted by how close its ink lies to the templates of its type.)
    out.inkDistance = std::numeric_limits<double>::infinity();
    for (const SymbolTemplate& t : Templates)
      if (t.type == best->type)
        out.inkDistance = std::min(out.inkDistance, symbolInkDistance(f, t.features));
    out.recognized = out.inkDistance <= InkThreshold;
  }
  else
    out.recognized = bestDistance <= Threshold;
  // The template's local frame on the sketch.
  const Point2 up = best->up.x() * f.axis + best->up.y() * f.normal;
  out.at = f.centre + f.scale * (best->origin.x() * f.axis + best->origin.y() * f.normal);
  if (best->type == StructureType::DipStrike)
  {
    double azimuth = std::atan2(up.x(), up.y()) * 180.0 / Pi;
    if (azimuth < 0)
      azimuth += 360.0;
    out.dipDirection = azimuth;
  }
  if (symbolHasBaseStroke(best->type) && hasBase)
  {
    out.trace = *base;
    if (isFault(best->type))
    {
      Point2 mean = Point2::Zero();
      std::size_t n = 0;
      for (const Polyline2& s : fixedPart)
        for (const Point2& p : s)
          mean += p, ++n;
      out.hangingWall = sideOfTrace(*base, mean / static_cast<double>(std::max<std::size_t>(n, 1)));
    }
  }
  return out;
}
}
