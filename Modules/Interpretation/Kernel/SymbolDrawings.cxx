#include "SymbolDrawings.h"

#include <array>
#include <cmath>

namespace geosketch
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

/// A barb's far end: from the tip back along the shaft, turned by `angle`.
Point2 barbEnd(const Point2& tip, const Point2& direction, double angle, double length)
{
  const double c = std::cos(angle), s = std::sin(angle);
  const Point2 back = -direction;
  return tip + length * Point2(c * back.x() - s * back.y(), s * back.x() + c * back.y());
}

/// The two barbs' far ends of a head at `tip` pointing along `direction`.
std::array<Point2, 2> barbs(const Point2& tip, const Point2& direction, const SymbolStyle& style)
{
  const double a = style.barbAngle * Pi / 180.0;
  return { barbEnd(tip, direction, a, style.barbLength), barbEnd(tip, direction, -a, style.barbLength) };
}

/// A shaft from `from` to `to` with a head at each tip in `tips` (`to`, or
/// `from` and `to` with `both`), each pointing along the shaft away from
/// its other end, drawn in the style's way (appended to `out`).
void shaftWithHeads(const Point2& from, const Point2& to, bool both, const SymbolStyle& style, std::vector<Polyline2>& out)
{
  const Point2 d = (to - from).normalized();
  const std::array<Point2, 2> atTo = barbs(to, d, style);
  std::array<Point2, 2> atFrom{};
  if (both)
    atFrom = barbs(from, -d, style);
  switch (style.arrowhead)
  {
    case SymbolStyle::Arrowhead::OneStroke:
      out.push_back({ from, to });
      out.push_back({ atTo[0], to, atTo[1] });
      if (both)
        out.push_back({ atFrom[0], from, atFrom[1] });
      break;
    case SymbolStyle::Arrowhead::TwoStrokes:
      out.push_back({ from, to });
      out.push_back({ to, atTo[0] });
      out.push_back({ to, atTo[1] });
      if (both)
      {
        out.push_back({ from, atFrom[0] });
        out.push_back({ from, atFrom[1] });
      }
      break;
    case SymbolStyle::Arrowhead::WithShaft:
    {
      // The shaft drawn on into one barb at each end; the other barbs apart.
      Polyline2 shaft;
      if (both)
        shaft.push_back(atFrom[0]);
      shaft.insert(shaft.end(), { from, to, atTo[0] });
      out.push_back(shaft);
      out.push_back({ to, atTo[1] });
      if (both)
        out.push_back({ from, atFrom[1] });
      break;
    }
  }
}

/// A shaft of length 1 through the origin along `direction`, with a head at
/// each end pointing outward, or (`outward` false) with the heads' tips
/// near the origin on either side, pointing at it.
void doubleArrow(const Point2& direction, bool outward, const SymbolStyle& style, std::vector<Polyline2>& out)
{
  const Point2 end = 0.5 * direction;
  if (outward)
  {
    shaftWithHeads(-end, end, true, style, out);
    return;
  }
  const double gap = 0.04;
  if (style.splitShaft)
  {
    // Two arrows from the ends, their tips short of the centre.
    shaftWithHeads(end, gap * direction, false, style, out);
    shaftWithHeads(-end, -gap * direction, false, style, out);
    return;
  }
  // One shaft across, the heads' tips on it near the centre.
  out.push_back({ -end, end });
  for (const double side : { 1.0, -1.0 })
  {
    const Point2 tip = side * gap * direction;
    const std::array<Point2, 2> b = barbs(tip, -side * direction, style);
    if (style.arrowhead == SymbolStyle::Arrowhead::TwoStrokes)
    {
      out.push_back({ tip, b[0] });
      out.push_back({ tip, b[1] });
    }
    else
      out.push_back({ b[0], tip, b[1] });
  }
}

void dropEmpty(std::vector<Polyline2>& strokes)
{
  std::vector<Polyline2> kept;
  for (auto& s : strokes)
    if (s.size() >= 2)
      kept.push_back(std::move(s));
  strokes.swap(kept);
}
}

std::vector<Polyline2> symbolFixedPart(StructureType type, const SymbolStyle& style)
{
  std::vector<Polyline2> out;
  switch (type)
  {
    case StructureType::DipStrike:
      out.push_back({ Point2(-0.5, 0), Point2(0.5, 0) });
      out.push_back({ Point2(0, 0), Point2(0, 1.0 / 3.0) });
      break;
    case StructureType::Anticline:
      doubleArrow(Point2(0, 1), true, style, out);
      break;
    case StructureType::Syncline:
      doubleArrow(Point2(0, 1), false, style, out);
      break;
    case StructureType::Dome:
      doubleArrow(Point2(1, 0), true, style, out);
      doubleArrow(Point2(0, 1), true, style, out);
      break;
    case StructureType::Basin:
      doubleArrow(Point2(1, 0), false, style, out);
      doubleArrow(Point2(0, 1), false, style, out);
      break;
    case StructureType::NormalFault:
    {
      // A bar of L/3 from the trace, on into a closed loop L/8 across.
      const double bar = 1.0 / 3.0, radius = 1.0 / 16.0;
      const Point2 centre(0, bar + radius);
      Polyline2 ball;
      for (int i = 0; i <= 16; ++i)
      {
        const double t = -Pi / 2 + 2 * Pi * i / 16.0;
        ball.emplace_back(centre + radius * Point2(std::cos(t), std::sin(t)));
      }
      if (style.ballApart)
      {
        out.push_back({ Point2(0, 0), Point2(0, bar) });
        out.push_back(ball);
      }
      else
      {
        Polyline2 stroke{ Point2(0, 0) };
        stroke.insert(stroke.end(), ball.begin(), ball.end());
        out.push_back(stroke);
      }
      break;
    }
    case StructureType::ReverseFault:
    {
      const int teeth = style.teeth < 2 ? 2 : style.teeth > 3 ? 3 : style.teeth;
      const double spacing = 0.3, halfBase = 0.08, height = 0.14;
      for (int k = 0; k < teeth; ++k)
      {
        const double x = (k - (teeth - 1) / 2.0) * spacing;
        Polyline2 tooth{ Point2(x - halfBase, 0), Point2(x, height), Point2(x + halfBase, 0) };
        if (style.closedTeeth)
          tooth.push_back(Point2(x - halfBase, 0));
        out.push_back(tooth);
      }
      break;
    }
  }
  dropEmpty(out);
  return out;
}

SymbolStrokes symbolStrokes(const Structure& st, double size, const SymbolStyle& style)
{
  SymbolStrokes out;
  // The local frame on the map: origin, +x and +y.
  Point2 origin = st.at, ex(1, 0), ey(0, 1);
  if (st.type == StructureType::DipStrike)
  {
    const double a = st.dipDirection * Pi / 180.0;
    ey = Point2(std::sin(a), std::cos(a)); // (azimuth: clockwise from north)
    ex = Point2(ey.y(), -ey.x());
  }
  else if (symbolHasBaseStroke(st.type) && st.trace.size() >= 2)
  {
    out.base = st.trace;
    double total = 0;
    for (std::size_t i = 1; i < st.trace.size(); ++i)
      total += (st.trace[i] - st.trace[i - 1]).norm();
    double along = 0;
    origin = st.trace.front();
    ex = (st.trace[1] - st.trace[0]).normalized();
    for (std::size_t i = 1; i < st.trace.size(); ++i)
    {
      const double l = (st.trace[i] - st.trace[i - 1]).norm();
      if (l > 0 && along + l >= total / 2)
      {
        origin = st.trace[i - 1] + (st.trace[i] - st.trace[i - 1]) * ((total / 2 - along) / l);
        ex = (st.trace[i] - st.trace[i - 1]) / l;
        break;
      }
      along += l;
    }
    ey = Point2(-ex.y(), ex.x()); // left of the trace
    if (isFault(st.type) && st.hangingWall == Side::Right)
      ey = -ey;
  }
  for (const Polyline2& local : symbolFixedPart(st.type, style))
  {
    Polyline2 placed;
    for (const Point2& p : local)
      placed.push_back(origin + size * (p.x() * ex + p.y() * ey));
    out.fixedPart.push_back(placed);
  }
  return out;
}

Polyline2 symbolBaseStroke(StructureType type, double length)
{
  if (!symbolHasBaseStroke(type))
    return {};
  return { Point2(-length / 2, 0), Point2(length / 2, 0) };
}

bool symbolHasBaseStroke(StructureType type)
{
  return type == StructureType::Anticline || type == StructureType::Syncline || type == StructureType::NormalFault ||
    type == StructureType::ReverseFault;
}

bool symbolNeedsDip(StructureType type)
{
  return type == StructureType::DipStrike || type == StructureType::NormalFault || type == StructureType::ReverseFault;
}
}
