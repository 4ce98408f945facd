#include "LayerCakeModel.h"

#include "SectionCurves.h"
#include "SegmentPredicates.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

namespace geosketch
{
double LayerCakeModel::tolerance() const
{
  return 1e-9 * std::hypot(frame.width, frame.height);
}

double boundarySpacing(const SectionFrame& frame)
{
  return std::max(frame.width, frame.height) / 150.0;
}

double joinDistance(const SectionFrame& frame)
{
  return 1e-3 * std::hypot(frame.width, frame.height);
}

namespace
{
const char* ruleName(CurveFault fault)
{
  return fault == CurveFault::SelfIntersection ? "self-intersection" : "not-a-function-of-x";
}

/// The curve with a vertex inserted wherever a segment passes x = c.
Polyline2 withVerticesAt(const Polyline2& curve, const std::vector<double>& xs)
{
  Polyline2 out;
  out.push_back(curve.front());
  for (std::size_t i = 1; i < curve.size(); ++i)
  {
    const Point2 a = curve[i - 1], b = curve[i];
    std::vector<double> ts;
    for (double c : xs)
      if ((a.x() < c && c < b.x()) || (b.x() < c && c < a.x()))
        ts.push_back((c - a.x()) / (b.x() - a.x()));
    std::sort(ts.begin(), ts.end());
    for (double t : ts)
    {
      Point2 q = a + t * (b - a);
      out.push_back(q);
    }
    out.push_back(b);
  }
  return out;
}

/// The curve's end at x = 0 (front) or x = width (back) made to lie on that
/// edge: cut where it passes beyond it, extended flat where it stops short.
void reachEdge(Polyline2& curve, bool back, double edge)
{
  if (back)
  {
    if (curve.back().x() < edge)
    {
      curve.emplace_back(edge, curve.back().y());
      return;
    }
    std::size_t j = curve.size();
    while (j > 0 && curve[j - 1].x() > edge)
      --j;
    if (j == curve.size())
      return; // ends on the edge
    if (j == 0)
    {
      curve = { Point2(edge, curve.front().y()) };
      return;
    }
    const Point2 a = curve[j - 1], b = curve[j];
    const Point2 q(edge, a.y() + (edge - a.x()) * (b.y() - a.y()) / (b.x() - a.x()));
    curve.resize(j);
    if (curve.back() != q)
      curve.push_back(q);
  }
  else
  {
    std::reverse(curve.begin(), curve.end());
    for (Point2& p : curve)
      p.x() = -p.x();
    reachEdge(curve, true, -edge);
    for (Point2& p : curve)
      p.x() = -p.x();
    std::reverse(curve.begin(), curve.end());
  }
}

struct Builder
{
  const SectionDocument& document;
  LayerCakeModel model;

  double width() const { return model.frame.width; }

  void reject(SectionStrokeOutcome& outcome, const char* rule, std::string message)
  {
    outcome.accepted = false;
    outcome.rule = rule;
    outcome.message = std::move(message);
  }

  /// The boundary curve of a stroke, or the rule it breaks.
  std::optional<Polyline2> boundaryCurve(const Polyline2& points, SectionStrokeOutcome& outcome)
  {
    const CurveFault fault = checkFunctionOfX(points);
    if (fault != CurveFault::None)
    {
      reject(outcome, ruleName(fault),
        fault == CurveFault::SelfIntersection ? "the boundary stroke crosses itself"
                                              : "the boundary stroke turns back in x (one height per x is needed)");
      return std::nullopt;
    }
    return densify(spanSection(orderedByX(points), width()), boundarySpacing(model.frame));
  }

  /// The first boundary (other than `except`) the curve crosses, or -1.
  int crossedBoundary(const Polyline2& curve, int except) const
  {
    for (std::size_t k = 0; k < model.boundaries.size(); ++k)
      if (static_cast<int>(k) != except &&
        curvesCross(curve, model.boundaries[k], width(), model.tolerance()))
        return static_cast<int>(k);
    return -1;
  }

  void sortLayers()
  {
    model.order.resize(model.boundaries.size());
    for (std::size_t k = 0; k < model.order.size(); ++k)
      model.order[k] = static_cast<int>(k);
    // Insertion sort: touching curves compare equal and keep drawing order.
    for (std::size_t i = 1; i < model.order.size(); ++i)
      for (std::size_t j = i; j > 0 &&
           curveBelow(model.boundaries[model.order[j]], model.boundaries[model.order[j - 1]], width(),
             model.tolerance());
           --j)
        std::swap(model.order[j], model.order[j - 1]);
  }

  void boundary(const SectionStroke& stroke, SectionStrokeOutcome& outcome)
  {
    auto curve = boundaryCurve(stroke.points, outcome);
    if (!curve)
      return;
    if (const int k = crossedBoundary(*curve, -1); k >= 0)
      return reject(outcome, "boundaries-cross", "the boundary crosses boundary " + std::to_string(k));
    model.boundaries.push_back(std::move(*curve));
    sortLayers();
  }

  bool boundaryExists(int k, SectionStrokeOutcome& outcome)
  {
    if (k >= 0 && k < static_cast<int>(model.boundaries.size()))
      return true;
    reject(outcome, "no-such-boundary",
      "there is no boundary " + std::to_string(k) + " (" + std::to_string(model.boundaries.size()) +
        " so far)");
    return false;
  }

  void redraw(const SectionStroke& stroke, SectionStrokeOutcome& outcome)
  {
    if (!boundaryExists(stroke.boundary, outcome))
      return;
    auto curve = boundaryCurve(stroke.points, outcome);
    if (!curve)
      return;
    if (const int k = crossedBoundary(*curve, stroke.boundary); k >= 0)
      return reject(outcome, "boundaries-cross", "the redrawn boundary crosses boundary " + std::to_string(k));
    model.boundaries[stroke.boundary] = std::move(*curve);
    sortLayers();
  }

  void fold(const SectionStroke& stroke, SectionStrokeOutcome& outcome)
  {
    std::vector<int> selected = stroke.boundaries;
    if (stroke.allBoundaries)
      for (std::size_t k = 0; k < model.boundaries.size(); ++k)
        selected.push_back(static_cast<int>(k));
    for (int k : selected)
      if (!boundaryExists(k, outcome))
        return;
    const CurveFault fault = checkFunctionOfX(stroke.points);
    if (fault != CurveFault::None)
      return reject(outcome, ruleName(fault),
        fault == CurveFault::SelfIntersection ? "the fold stroke crosses itself"
                                              : "the fold stroke turns back in x (one height per x is needed)");
    const Polyline2 s = orderedByX(stroke.points);
    const Point2 a = s.front(), b = s.back();
    auto offset = [&](double x) {
      const double chord = a.y() + (x - a.x()) * (b.y() - a.y()) / (b.x() - a.x());
      return heightAt(s, x) - chord;
    };
    std::vector<double> xs;
    for (const Point2& p : s)
      xs.push_back(p.x());
    auto folded = [&](const Polyline2& curve) {
      Polyline2 out = densify(withVerticesAt(curve, xs), boundarySpacing(model.frame));
      for (Point2& p : out)
        if (p.x() >= a.x() && p.x() <= b.x())
          p.y() += offset(p.x());
      return out;
    };
    std::vector<Polyline2> before = model.boundaries;
    for (int k : selected)
      model.boundaries[k] = folded(before[k]);
    for (int k : selected)
    {
      if (findSelfIntersection(model.boundaries[k]))
      {
        model.boundaries = before;
        return reject(outcome, "self-intersection", "boundary " + std::to_string(k) + " would cross itself");
      }
      if (const int other = crossedBoundary(model.boundaries[k], k); other >= 0)
      {
        model.boundaries = before;
        return reject(outcome, "boundaries-cross",
          "the fold makes boundary " + std::to_string(k) + " cross boundary " + std::to_string(other));
      }
    }
    // A fold of every boundary folds the faults already there as well.
    if (stroke.allBoundaries)
      for (LayerCakeFault& f : model.faults)
        for (Polyline2& piece : f.pieces)
          piece = folded(piece);
    sortLayers();
  }

  /// Where the fault crosses a curve and where that point goes: P at arc
  /// length `fromArc` along the fault, moved to arc length `toArc`.
  struct Crossing
  {
    std::size_t segment = 0; // of the curve
    bool rightHangs = true;  // the part after P (in the curve's order) is the hanging wall
    Point2 from, to;
    double fromArc = 0, toArc = 0;
    std::size_t fromVertex = 0, toVertex = 0; // in the fault's final polyline
  };

  std::optional<Crossing> crossingOf(const Polyline2& curve, const Polyline2& fault, int hangingSide, double walk)
  {
    const auto c = firstCrossing(curve, fault);
    if (!c)
      return std::nullopt;
    Crossing out;
    out.segment = c->curveSegment;
    out.from = c->point;
    // The side of the first vertex off the fault on each side of P.
    auto sideFrom = [&](std::size_t i, int step) {
      for (; i < curve.size(); i += step)
        if (curve[i] != c->point)
          if (const int side = sideOfPolyline(fault, curve[i]))
            return side;
      return 0;
    };
    const int after = sideFrom(c->curveSegment + 1, 1);
    const int before = sideFrom(c->curveSegment, -1);
    out.rightHangs = after != 0 ? after == hangingSide : before != hangingSide;
    out.fromArc = arcLengthAt(fault, c->cutSegment, c->point);
    out.to = walkAlong(fault, out.fromArc, walk);
    out.toArc = out.fromArc + walk;
    return out;
  }

  /// The curve with its hanging-wall part moved: the footwall part up to P,
  /// the fault's vertices from P to where P went (`path`, boundaries only),
  /// then the hanging-wall part shifted by (P' - P).
  /// Where the boundaries' hanging-wall points went, point by point (for
  /// the earlier faults, whose traces share those points).
  using Moves = std::map<std::pair<double, double>, Point2>;

  Polyline2 displaced(const Polyline2& curve, const Crossing& c, const Polyline2& fault, bool isBoundary,
    Moves* moves = nullptr)
  {
    const Point2 p = fault[c.fromVertex], q = fault[c.toVertex];
    Polyline2 left{ p }, right{ p };
    for (std::size_t i = c.segment + 1; i-- > 0;)
      if ((curve[i] - left.back()).norm() > model.tolerance())
        left.push_back(curve[i]);
    for (std::size_t i = c.segment + 1; i < curve.size(); ++i)
      if ((curve[i] - right.back()).norm() > model.tolerance())
        right.push_back(curve[i]);
    const Polyline2& foot = c.rightHangs ? left : right;
    const Polyline2& hanging = c.rightHangs ? right : left;
    const Point2 shift = q - p;
    Polyline2 out;
    for (std::size_t i = foot.size(); i-- > 0;)
      out.push_back(foot[i]);
    if (isBoundary)
    {
      if (c.toVertex > c.fromVertex)
        for (std::size_t v = c.fromVertex + 1; v < c.toVertex; ++v)
          out.push_back(fault[v]);
      else
        for (std::size_t v = c.fromVertex; v-- > c.toVertex + 1;)
          out.push_back(fault[v]);
    }
    out.push_back(q);
    for (std::size_t i = 1; i < hanging.size(); ++i)
    {
      const std::pair<double, double> key(hanging[i].x(), hanging[i].y());
      Point2 moved = hanging[i] + shift;
      if (moves && isBoundary)
        moves->emplace(key, moved);
      else if (moves)
      {
        const auto it = moves->find(key);
        if (it != moves->end())
          moved = it->second;
      }
      out.push_back(moved);
    }
    if (!c.rightHangs)
      std::reverse(out.begin(), out.end());
    if (isBoundary)
    {
      reachEdge(out, false, 0.0);
      reachEdge(out, true, width());
    }
    return out;
  }

  void fault(const SectionStroke& stroke, int index, SectionStrokeOutcome& outcome)
  {
    Polyline2 curve;
    for (const Point2& p : stroke.points)
      if (curve.empty() || p != curve.back())
        curve.push_back(p);
    if (curve.size() < 2 || findSelfIntersection(curve))
      return reject(outcome, "self-intersection", "the fault curve crosses itself");
    // Walking "up" the fault is walking toward its higher end.
    if (curve.back().y() < curve.front().y())
      std::reverse(curve.begin(), curve.end());
    const bool blind = curve.back().y() < model.frame.height - model.tolerance();
    // An end on the section's edge (or beyond it) goes on beyond it, so a
    // later fault that moves this one still finds its trace up to the edge.
    const Box2 inner{ model.tolerance(), model.tolerance(), width() - model.tolerance(),
      model.frame.height - model.tolerance() };
    const double beyond = std::hypot(width(), model.frame.height);
    if (!inner.containsStrictly(curve.front()))
      curve.insert(curve.begin(), curve.front() + beyond * (curve.front() - curve[1]).normalized());
    if (!inner.containsStrictly(curve.back()))
      curve.push_back(curve.back() + beyond * (curve.back() - curve[curve.size() - 2]).normalized());

    LayerCakeFault f;
    f.stroke = index;
    const Point2 chord = curve.back() - curve.front();
    const Point2 leftNormal(-chord.y(), chord.x());
    const Point2 forceMid = 0.5 * (stroke.forceFrom + stroke.forceTo);
    if (std::abs(leftNormal.y()) > 1e-6 * chord.norm())
      f.hangingWallSide = leftNormal.y() > 0 ? 1 : -1;
    else // a vertical fault: the side the force is drawn on moves
      f.hangingWallSide = sideOfPolyline(curve, forceMid) >= 0 ? 1 : -1;
    const Point2 force = stroke.forceTo - stroke.forceFrom;
    Point2 nearest;
    const double d0 = distanceToPolyline(curve, stroke.forceFrom, &nearest);
    if (d0 > model.tolerance())
      f.reverse = force.dot(nearest - stroke.forceFrom) > 0;
    else
      f.reverse = distanceToPolyline(curve, stroke.forceTo) < d0;
    f.slip = force.norm();
    f.blind = blind;
    const double walk = f.reverse ? f.slip : -f.slip;

    // First where the fault crosses each boundary and each earlier fault.
    const std::size_t nb = model.boundaries.size();
    std::vector<std::optional<Crossing>> crossings(nb);
    std::vector<std::vector<std::optional<Crossing>>> faultCrossings(model.faults.size());
    bool crossesAny = false;
    for (std::size_t k = 0; k < nb; ++k)
    {
      crossings[k] = crossingOf(model.boundaries[k], curve, f.hangingWallSide, walk);
      crossesAny = crossesAny || crossings[k].has_value();
    }
    if (!crossesAny)
      return reject(outcome, "fault-crosses-nothing", "the fault curve crosses no boundary");
    for (std::size_t j = 0; j < model.faults.size(); ++j)
      for (const Polyline2& piece : model.faults[j].pieces)
        faultCrossings[j].push_back(crossingOf(piece, curve, f.hangingWallSide, walk));

    // The fault's polyline keeps all those points as vertices, exactly: the
    // curves that run along it use the very same points.
    struct OnFault
    {
      double arc;
      Point2 point;
      std::size_t* vertex;
    };
    std::vector<OnFault> all;
    std::vector<std::size_t> curveVertex(curve.size());
    double arc = 0.0;
    for (std::size_t i = 0; i < curve.size(); ++i)
    {
      if (i > 0)
        arc += (curve[i] - curve[i - 1]).norm();
      all.push_back({ arc, curve[i], &curveVertex[i] });
    }
    auto addCrossing = [&](std::optional<Crossing>& c) {
      if (!c)
        return;
      all.push_back({ c->fromArc, c->from, &c->fromVertex });
      all.push_back({ c->toArc, c->to, &c->toVertex });
    };
    for (auto& c : crossings)
      addCrossing(c);
    for (auto& list : faultCrossings)
      for (auto& c : list)
        addCrossing(c);
    std::stable_sort(all.begin(), all.end(), [](const OnFault& a, const OnFault& b) { return a.arc < b.arc; });
    Polyline2 line;
    for (const OnFault& o : all)
    {
      if (line.empty() || (o.point - line.back()).norm() > model.tolerance())
        line.push_back(o.point);
      *o.vertex = line.size() - 1;
    }

    std::vector<Polyline2> boundaries = model.boundaries;
    Moves moves;
    for (std::size_t k = 0; k < nb; ++k)
      if (crossings[k])
        boundaries[k] = displaced(boundaries[k], *crossings[k], line, true, &moves);
    for (std::size_t k = 0; k < boundaries.size(); ++k)
    {
      if (findSelfIntersection(boundaries[k]))
        return reject(outcome, "boundaries-cross",
          "the displacement makes boundary " + std::to_string(k) + " cross itself");
      for (std::size_t j = 0; j < k; ++j)
        if (curvesCross(boundaries[k], boundaries[j], width(), model.tolerance()))
          return reject(outcome, "boundaries-cross",
            "the displacement makes boundary " + std::to_string(k) + " cross boundary " + std::to_string(j));
    }
    // The faults already there are offset as the boundaries are: cut where
    // this one crosses them, their hanging-wall parts moved.
    for (std::size_t j = 0; j < model.faults.size(); ++j)
    {
      std::vector<Polyline2> pieces;
      for (std::size_t i = 0; i < model.faults[j].pieces.size(); ++i)
      {
        const Polyline2& piece = model.faults[j].pieces[i];
        const std::optional<Crossing>& c = faultCrossings[j][i];
        if (!c)
        {
          // A trace wholly in the hanging wall of a fault through the
          // section moves with it: its points as the boundaries' did, the
          // others with the nearest crossing's displacement.
          const Point2 middle = piece[piece.size() / 2];
          Polyline2 kept = piece;
          if (!f.blind && sideOfPolyline(curve, middle) == f.hangingWallSide)
            for (Point2& p : kept)
            {
              const auto it = moves.find({ p.x(), p.y() });
              if (it != moves.end())
              {
                p = it->second;
                continue;
              }
              double best = std::numeric_limits<double>::infinity();
              Point2 shift = Point2::Zero();
              for (const auto& ck : crossings)
                if (ck && (ck->from - p).norm() < best)
                {
                  best = (ck->from - p).norm();
                  shift = line[ck->toVertex] - line[ck->fromVertex];
                }
              p += shift;
            }
          pieces.push_back(std::move(kept));
          continue;
        }
        const Polyline2 moved = displaced(piece, *c, line, false, &moves);
        const Point2 p = line[c->fromVertex], q = line[c->toVertex];
        std::size_t cut = moved.size();
        for (std::size_t v = 0; v + 1 < moved.size() && cut == moved.size(); ++v)
          if ((moved[v] == p && moved[v + 1] == q) || (moved[v] == q && moved[v + 1] == p))
            cut = v + 1;
        Polyline2 first(moved.begin(), moved.begin() + static_cast<std::ptrdiff_t>(cut));
        Polyline2 second(moved.begin() + static_cast<std::ptrdiff_t>(cut), moved.end());
        for (Polyline2* part : { &first, &second })
          if (part->size() >= 2)
            pieces.push_back(std::move(*part));
      }
      model.faults[j].pieces = std::move(pieces);
    }
    f.pieces.push_back(std::move(line));
    model.boundaries = std::move(boundaries);
    model.faults.push_back(std::move(f));
    sortLayers();
  }

  void texture(const SectionStroke& stroke, int index, SectionStrokeOutcome& outcome)
  {
    if (stroke.layer < 0 || stroke.layer >= model.layerCount())
      return reject(outcome, "no-such-layer",
        "there is no layer " + std::to_string(stroke.layer) + " (" + std::to_string(model.layerCount()) +
          " so far)");
    for (const Polyline2& g : stroke.guides)
    {
      const CurveFault fault = checkFunctionOfX(g);
      if (fault != CurveFault::None)
        return reject(outcome, ruleName(fault),
          fault == CurveFault::SelfIntersection ? "a texture guide crosses itself"
                                                : "a texture guide turns back in x (one height per x is needed)");
    }
    // Two guides that cross bound no strip.
    if (stroke.guides.size() == 2)
    {
      if (curvesCross(spannedGuide(stroke.guides[0]), spannedGuide(stroke.guides[1]), width(), model.tolerance()))
        return reject(outcome, "boundaries-cross", "the texture's two guides cross");
    }
    LayerTexture t;
    t.stroke = index;
    t.layer = stroke.layer;
    model.textures.push_back(t);
  }

  /// A texture guide as a curve over the section (ordered, spanning it, densified).
  Polyline2 spannedGuide(const Polyline2& guide) const
  {
    return densify(spanSection(orderedByX(guide), width()), boundarySpacing(model.frame));
  }

  /// The strips of the texture strokes, from the final boundaries.
  void placeTextures()
  {
    for (LayerTexture& t : model.textures)
    {
      const SectionStroke& stroke = document.strokes[t.stroke];
      if (stroke.guides.size() == 2)
      {
        Polyline2 a = spannedGuide(stroke.guides[0]), b = spannedGuide(stroke.guides[1]);
        auto mean = [](const Polyline2& p) {
          double s = 0;
          for (const Point2& q : p)
            s += q.y();
          return s / p.size();
        };
        if (mean(a) > mean(b))
          std::swap(a, b);
        t.bottom = std::move(a);
        t.top = std::move(b);
        continue;
      }
      // One guide: its copies shifted just below and just above the layer.
      const double h = model.frame.height;
      double layerLow = 0.0, layerHigh = h;
      if (t.layer > 0)
      {
        layerLow = h;
        for (const Point2& p : model.boundaries[model.order[t.layer - 1]])
          layerLow = std::min(layerLow, std::clamp(p.y(), 0.0, h));
      }
      if (t.layer < model.layerCount() - 1)
      {
        layerHigh = 0.0;
        for (const Point2& p : model.boundaries[model.order[t.layer]])
          layerHigh = std::max(layerHigh, std::clamp(p.y(), 0.0, h));
      }
      const Polyline2 g = spannedGuide(stroke.guides[0]);
      double gLow = g.front().y(), gHigh = gLow;
      for (const Point2& p : g)
      {
        gLow = std::min(gLow, p.y());
        gHigh = std::max(gHigh, p.y());
      }
      t.bottom = g;
      t.top = g;
      for (Point2& p : t.bottom)
        p.y() += layerLow - gHigh;
      for (Point2& p : t.top)
        p.y() += layerHigh - gLow;
    }
  }

  LayerCakeModel run()
  {
    model.frame = document.section;
    for (std::size_t i = 0; i < document.strokes.size(); ++i)
    {
      const SectionStroke& stroke = document.strokes[i];
      SectionStrokeOutcome outcome;
      outcome.index = static_cast<int>(i);
      outcome.op = stroke.op;
      switch (stroke.op)
      {
        case SectionOp::Boundary:
          boundary(stroke, outcome);
          break;
        case SectionOp::Redraw:
          redraw(stroke, outcome);
          break;
        case SectionOp::Fold:
          fold(stroke, outcome);
          break;
        case SectionOp::Fault:
          fault(stroke, outcome.index, outcome);
          break;
        case SectionOp::Texture:
          texture(stroke, outcome.index, outcome);
          break;
        case SectionOp::Draw:
          model.drawings.push_back(
            ProjectedDrawing{ outcome.index, stroke.view, stroke.points, stroke.color, stroke.width });
          break;
      }
      model.strokes.push_back(std::move(outcome));
    }
    placeTextures();
    return std::move(model);
  }
};
}

LayerCakeModel buildLayerCake(const SectionDocument& document)
{
  Builder builder{ document, {} };
  return builder.run();
}

int layerAt(const LayerCakeModel& model, const Point2& p)
{
  if (!(p.x() >= 0.0 && p.x() <= model.frame.width && p.y() >= 0.0 && p.y() <= model.frame.height))
    return -1;
  int layer = 0;
  for (const Polyline2& curve : model.boundaries)
    if (sideOfCurve(curve, p, model.tolerance()) >= 0)
      ++layer;
  return layer;
}
}
