// The contacts graph (ContactGraph.h): the queries (a stroke's crossings,
// point location, rays), the editing of the arrangement (splits, chains,
// their undoing) and insertion rule by rule. The arrangement's types:
// ContactArrangement.h; the edge grid: EdgeGrid.h; unconformities, series
// labels and the series tree: SeriesLabels.h, SeriesTree.h.
#include "ContactGraph.h"

#include "ContactArrangement.h"
#include "EdgeGrid.h"
#include "SegmentPredicates.h"
#include "SeriesLabels.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <set>
#include <unordered_map>

namespace geosketch
{
namespace
{
using namespace contacts;

/// A point where a stroke meets the graph.
struct Hit
{
  std::size_t segment = 0; // stroke segment index
  EPoint point;
};

/// How to undo one edge split.
struct SplitRecord
{
  Vertex vertex;
  Curve original;
  EPoint sourcePoint; // source of the halfedge that carried `info`
  HalfedgeInfo info, twinInfo;
};

double ringArea(const Polyline2& ring)
{
  double a = 0.0;
  for (std::size_t i = 0, n = ring.size(); i < n; ++i)
  {
    const Point2& p = ring[i];
    const Point2& q = ring[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

template <typename Circulator>
Polyline2 ringOf(Circulator start)
{
  Polyline2 ring;
  Circulator c = start;
  do
  {
    ring.push_back(approx(c->source()->point()));
  } while (++c != start);
  return ring;
}
}

struct ContactGraph::Impl
{
  Box2 Bounds;
  mutable Arrangement Arr;
  EdgeGrid Grid;
  std::vector<std::string> RockNames;
  std::unordered_map<std::string, int> RockIds;
  SeriesLabels Series; // unconformities, series labels, the series tree

  Impl(const Box2& bounds, const std::string& baseRock)
    : Bounds(bounds)
    , Grid(bounds)
  {
    const EPoint p0(bounds.xmin, bounds.ymin), p1(bounds.xmax, bounds.ymin),
      p2(bounds.xmax, bounds.ymax), p3(bounds.xmin, bounds.ymax);
    Halfedge e0 = Arr.insert_in_face_interior(Curve(p0, p1), Arr.unbounded_face());
    Vertex v0 = e0->source()->point() == p0 ? e0->source() : e0->target();
    Vertex v1 = e0->source()->point() == p1 ? e0->source() : e0->target();
    Halfedge e1 = insertFromVertex(p2, v1);
    Halfedge e2 = insertFromVertex(p3, e1->target());
    Halfedge e3 = insertBetween(e2->target(), v0);
    for (Halfedge h : { e0, e1, e2, e3 })
      Grid.insert(h);
    const int base = rockId(baseRock);
    for (auto f = Arr.faces_begin(); f != Arr.faces_end(); ++f)
      if (!f->is_unbounded())
        f->set_data(FaceInfo{ base, 0 });
    Series = SeriesLabels(base);
  }

  /// A deep copy. CGAL copies the arrangement's records in the order of
  /// the original's lists (Arr_dcel_base::assign), so the k-th halfedge of
  /// the copy is the copy of the k-th of the original: the grid lists the
  /// copy's halfedges in the same cells, in the same order, and the copy
  /// answers every query as the original does.
  Impl(const Impl& other)
    : Bounds(other.Bounds)
    , Arr(other.Arr)
    , Grid(gridOfCopy(other))
    , RockNames(other.RockNames)
    , RockIds(other.RockIds)
    , Series(other.Series)
  {
  }
  Impl& operator=(const Impl&) = delete;

  /// The grid of `other` for this arrangement, a copy of other's: each of
  /// other's halfedges notes its place in the list (HalfedgeInfo::index),
  /// which names its copy.
  EdgeGrid gridOfCopy(const Impl& other) const
  {
    std::vector<Halfedge> copies;
    copies.reserve(other.Arr.number_of_halfedges());
    auto a = other.Arr.halfedges_begin();
    auto b = Arr.halfedges_begin();
    for (; a != other.Arr.halfedges_end() && b != Arr.halfedges_end(); ++a, ++b)
    {
      a->data().index = static_cast<std::uint32_t>(copies.size());
      copies.push_back(b);
    }
    if (a != other.Arr.halfedges_end() || b != Arr.halfedges_end())
      throw std::logic_error("contacts graph: the copy of the arrangement has another number of halfedges");
    // (The pairing is CGAL's order; it must also keep every halfedge's twin
    // and successor.)
    a = other.Arr.halfedges_begin();
    for (std::size_t k = 0; k < copies.size(); ++k, ++a)
      if (copies[a->twin()->data().index] != copies[k]->twin() || copies[a->next()->data().index] != copies[k]->next())
        throw std::logic_error("contacts graph: the copy of the arrangement is not in the original's order");
    return other.Grid.translated([&](Halfedge h) { return copies[h->data().index]; });
  }

  int rockId(const std::string& name)
  {
    auto it = RockIds.find(name);
    if (it != RockIds.end())
      return it->second;
    const int id = static_cast<int>(RockNames.size());
    RockNames.push_back(name);
    RockIds.emplace(name, id);
    return id;
  }

  // ---------------------------------------------------------------- queries

  /// The first two distinct points where the polyline meets the graph, in
  /// drawing order (the closing segment included when `closed`). `count` says
  /// whether there were 0, 1 or at least 2.
  std::vector<Hit> firstHits(const std::vector<EPoint>& pts, bool closed) const
  {
    std::vector<Hit> hits;
    const std::size_t segments = closed ? pts.size() : pts.size() - 1;
    for (std::size_t k = 0; k < segments && hits.size() < 2; ++k)
    {
      const EPoint& a = pts[k];
      const EPoint& b = pts[(k + 1) % pts.size()];
      if (a == b)
        continue;
      const ESegment s(a, b);
      const Point2 pa = approx(a), pb = approx(b);
      std::vector<EPoint> here;
      Grid.visit(std::min(pa.x(), pb.x()), std::min(pa.y(), pb.y()), std::max(pa.x(), pb.x()),
        std::max(pa.y(), pb.y()),
        [&](Halfedge h)
        {
          const ESegment e = segmentOf(h);
          if (!CGAL::do_intersect(s, e))
            return;
          const auto result = CGAL::intersection(s, e);
          if (!result)
            return;
          if (const EPoint* p = boost::get<EPoint>(&*result))
            here.push_back(*p);
          else if (const ESegment* o = boost::get<ESegment>(&*result))
            here.push_back(CGAL::has_smaller_distance_to_point(a, o->source(), o->target())
                ? o->source()
                : o->target());
        });
      std::sort(here.begin(), here.end(), [&](const EPoint& p, const EPoint& q)
        { return CGAL::has_smaller_distance_to_point(a, p, q); });
      for (const EPoint& p : here)
      {
        if (!hits.empty() && hits.back().point == p)
          continue;
        hits.push_back(Hit{ k, p });
        if (hits.size() == 2)
          break;
      }
    }
    return hits;
  }

  /// Calls visit(h) once for each edge listed in the grid cells that the
  /// segment from p to far crosses, cell by cell from p; after each cell,
  /// goOn(exitT) (exitT: where the segment leaves the cell, 0 to 1) says
  /// whether to walk on.
  template <typename Visit, typename GoOn>
  void edgesAlong(const Point2& p, const Point2& far, Visit&& visit, GoOn&& goOn) const
  {
    const std::uint32_t stamp = Grid.nextStamp();
    Grid.walk(p, far,
      [&](const std::vector<Halfedge>& cell, double exitT)
      {
        for (Halfedge h : cell)
          if (h->data().visit != stamp)
          {
            h->data().visit = stamp;
            visit(h);
          }
        return goOn(exitT);
      });
  }

  /// Ray shooting: the nearest edge that the ray from p along dir meets.
  /// Returns false when the ray passes exactly through a vertex (the caller
  /// then tries another direction) or meets nothing.
  bool shoot(const Point2& p, const Point2& dir, Halfedge& hitEdge, EPoint& hitPoint,
    bool& degenerate) const
  {
    degenerate = false;
    const double reach = 4.0 * Bounds.diagonal() + (p - Point2(Bounds.xmin, Bounds.ymin)).norm();
    const Point2 far = p + dir.normalized() * reach;
    const EPoint ep = exact(p);
    const ESegment ray(ep, exact(far));
    bool found = false;
    double bestT = std::numeric_limits<double>::infinity();
    const double length = (far - p).norm();
    edgesAlong(p, far,
      [&](Halfedge h)
      {
        const ESegment e = segmentOf(h);
        if (!CGAL::do_intersect(ray, e))
          return;
        const auto result = CGAL::intersection(ray, e);
        if (!result)
          return;
        EPoint q;
        if (const EPoint* x = boost::get<EPoint>(&*result))
          q = *x;
        else
        {
          degenerate = true; // the ray runs along an edge
          return;
        }
        const double t = (approx(q) - p).norm() / length;
        if (!found || CGAL::has_smaller_distance_to_point(ep, q, hitPoint))
        {
          if (found && q == hitPoint)
            return;
          found = true;
          hitEdge = h;
          hitPoint = q;
          bestT = t;
        }
      },
      [&](double exitT)
      {
        // A hit inside the cells walked so far cannot be beaten later.
        return !(found && bestT <= exitT + 1e-12);
      });
    if (!found)
      return false;
    if (hitPoint == hitEdge->source()->point() || hitPoint == hitEdge->target()->point())
      degenerate = true;
    if (degenerate)
      return false;
    return true;
  }

  /// Directions tried for ray shooting; irrational-looking slopes avoid
  /// passing through vertices of hand-drawn curves.
  static const std::vector<Point2>& probeDirections()
  {
    static const std::vector<Point2> dirs = { { 0.8191520443, 0.5735764364 },
      { -0.3090169944, 0.9510565163 }, { -0.9396926208, -0.3420201433 },
      { 0.1736481777, -0.9848077530 }, { 0.6427876097, -0.7660444431 } };
    return dirs;
  }

  Face faceOf(Halfedge h, const EPoint& p) const
  {
    // The incident face of a halfedge lies to its left.
    const auto o = CGAL::orientation(h->source()->point(), h->target()->point(), p);
    return o == CGAL::RIGHT_TURN ? h->twin()->face() : h->face();
  }

  /// The face holding p from a ray shot in double precision, when the
  /// answer is certain with margins of 1e-9 of the map's diagonal: the
  /// nearest edge the ray meets is crossed away from its ends (no vertex
  /// near the ray), no other edge is met about as near, and p lies off the
  /// edge. Nothing otherwise (exact shooting then decides). Point location
  /// is most of building a model's constraints (two per contact sample), and
  /// exact constructions of every crossing made it ten times slower.
  std::optional<Face> locateFaceQuickly(const Point2& p) const
  {
    const double diagonal = Bounds.diagonal();
    if (!(diagonal > 0) || !std::isfinite(diagonal))
      return std::nullopt;
    const double tol = 1e-9 * diagonal;
    const Point2 dir = probeDirections().front().normalized();
    const double reach = 4.0 * diagonal + (p - Point2(Bounds.xmin, Bounds.ymin)).norm();
    const Point2 far = p + dir * reach;
    auto cross = [](const Point2& u, const Point2& v) { return u.x() * v.y() - u.y() * v.x(); };
    bool doubtful = false, found = false;
    double best = std::numeric_limits<double>::infinity(), second = best, bestSide = 0;
    Halfedge bestEdge;
    edgesAlong(p, far,
      [&](Halfedge h)
      {
        const Point2 a = approx(h->source()->point()), b = approx(h->target()->point());
        // The ends' distances from the ray's line (signed).
        const double da = cross(dir, a - p), db = cross(dir, b - p);
        if ((da > tol && db > tol) || (da < -tol && db < -tol))
          return; // both on one side
        if (std::abs(da) <= tol || std::abs(db) <= tol)
        {
          // An end near the line: doubtful if it is ahead of p.
          const Point2& end = std::abs(da) <= tol ? a : b;
          if ((end - p).dot(dir) >= -tol)
            doubtful = true;
          return;
        }
        const double u = da / (da - db);
        const double along = (a + u * (b - a) - p).dot(dir);
        if (along < -tol)
          return; // behind p
        if (along <= tol)
        {
          doubtful = true; // p on the edge, or about
          return;
        }
        if (along < best)
        {
          second = best;
          best = along;
          bestEdge = h;
          bestSide = cross(b - a, p - a) / (b - a).norm(); // p's distance from the edge's line, signed
          found = true;
        }
        else
          second = std::min(second, along);
      },
      [&](double exitT)
      {
        // (Stop once no later cell can hold a hit as near as the best.)
        return !doubtful && !(found && best + tol <= exitT * reach);
      });
    if (doubtful || !found || second - best <= tol || std::abs(bestSide) <= tol)
      return std::nullopt;
    // The incident face of a halfedge lies to its left.
    return bestSide < 0 ? bestEdge->twin()->face() : bestEdge->face();
  }

  Face locateFace(const Point2& p) const
  {
    if (!Bounds.contains(p))
      return Arr.unbounded_face();
    if (const auto quick = locateFaceQuickly(p))
      return *quick;
    return locateFaceExactly(p);
  }

  Face locateFaceExactly(const Point2& p) const
  {
    if (!Bounds.contains(p))
      return Arr.unbounded_face();
    for (const Point2& dir : probeDirections())
    {
      Halfedge h;
      EPoint q;
      bool degenerate = false;
      if (shoot(p, dir, h, q, degenerate))
        return faceOf(h, exact(p));
      if (!degenerate)
        break;
    }
    // Every probe passed through a vertex: fall back on a tiny rotation.
    for (int k = 1; k < 64; ++k)
    {
      const double a = 0.1 * k;
      Halfedge h;
      EPoint q;
      bool degenerate = false;
      if (shoot(p, Point2(std::cos(a), std::sin(a)), h, q, degenerate))
        return faceOf(h, exact(p));
    }
    return Arr.unbounded_face();
  }

  // ---------------------------------------------------------------- editing

  void setEdgeInfo(Halfedge h, const HalfedgeInfo& along, const HalfedgeInfo& against)
  {
    HalfedgeInfo a = along, b = against;
    a.visit = b.visit = 0;
    h->set_data(a);
    h->twin()->set_data(b);
  }

  /// Whether p lies on an edge or vertex of the graph (exactly).
  bool onGraph(const EPoint& p) const
  {
    const Point2 ap = approx(p);
    const double eps = 1e-9 * std::max(1.0, Bounds.diagonal());
    bool on = false;
    Grid.visit(ap.x() - eps, ap.y() - eps, ap.x() + eps, ap.y() + eps,
      [&](Halfedge h) { on = on || segmentOf(h).has_on(p); });
    return on;
  }

  /// The vertex at p, which lies on the graph: an existing vertex or a new
  /// one made by splitting the edge through p.
  Vertex vertexOnGraph(const EPoint& p, std::vector<SplitRecord>& splits)
  {
    const Point2 ap = approx(p);
    const double eps = 1e-9 * std::max(1.0, Bounds.diagonal());
    Halfedge target;
    bool haveTarget = false;
    Vertex existing;
    bool haveVertex = false;
    Grid.visit(ap.x() - eps, ap.y() - eps, ap.x() + eps, ap.y() + eps,
      [&](Halfedge h)
      {
        if (haveVertex)
          return;
        if (h->source()->point() == p)
        {
          existing = h->source();
          haveVertex = true;
        }
        else if (h->target()->point() == p)
        {
          existing = h->target();
          haveVertex = true;
        }
        else if (!haveTarget && segmentOf(h).has_on(p))
        {
          target = h;
          haveTarget = true;
        }
      });
    if (haveVertex)
      return existing;
    if (!haveTarget)
      throw std::logic_error("contacts graph: an intersection point is on no edge");
    return splitEdge(target, p, splits);
  }

  Vertex splitEdge(Halfedge e, const EPoint& p, std::vector<SplitRecord>& splits)
  {
    const Curve c = e->curve();
    SplitRecord record{ Vertex(), c, e->source()->point(), e->data(), e->twin()->data() };
    Grid.remove(e);
    Halfedge first = Arr.split_edge(e, Curve(c.source(), p), Curve(p, c.target()));
    // `first` runs from e's source to p; its next runs from p to e's target.
    Halfedge second = first->next();
    setEdgeInfo(first, record.info, record.twinInfo);
    setEdgeInfo(second, record.info, record.twinInfo);
    Grid.insert(first);
    Grid.insert(second);
    record.vertex = first->target();
    splits.push_back(record);
    return record.vertex;
  }

  void undoSplit(const SplitRecord& record)
  {
    Vertex v = record.vertex;
    Halfedge in = v->incident_halfedges(); // target is v
    Halfedge out = in->next();
    Grid.remove(in);
    Grid.remove(out);
    Halfedge merged = Arr.merge_edge(in, out, record.original);
    if (merged->source()->point() == record.sourcePoint)
      setEdgeInfo(merged, record.info, record.twinInfo);
    else
      setEdgeInfo(merged, record.twinInfo, record.info);
    Grid.insert(merged);
  }

  Halfedge insertFromVertex(const EPoint& next, Vertex from)
  {
    const Curve c(from->point(), next);
    Halfedge h = CGAL::compare_xy(from->point(), next) == CGAL::SMALLER
      ? Arr.insert_from_left_vertex(c, from)
      : Arr.insert_from_right_vertex(c, from);
    if (h->source() != from)
      h = h->twin();
    return h;
  }

  Halfedge insertBetween(Vertex from, Vertex to)
  {
    Halfedge h = Arr.insert_at_vertices(Curve(from->point(), to->point()), from, to);
    if (h->source() != from)
      h = h->twin();
    return h;
  }

  /// Inserts the polyline from vertex `from` through the points [first, last)
  /// to vertex `to` (which closes it), as edges of contact `stroke`, appending
  /// the halfedges (in drawing direction) to `chain`. The points must not lie
  /// on the graph and the segments must cross nothing.
  template <typename Iterator>
  void insertChain(int stroke, Vertex from, Iterator first, Iterator last, Vertex to,
    std::vector<Halfedge>& chain)
  {
    const HalfedgeInfo info{ stroke, false, 0 };
    auto add = [&](Halfedge h)
    {
      setEdgeInfo(h, info, info);
      Grid.insert(h);
      chain.push_back(h);
    };
    Vertex prev = from;
    for (Iterator it = first; it != last; ++it)
    {
      Halfedge h = insertFromVertex(*it, prev);
      add(h);
      prev = h->target();
    }
    add(insertBetween(prev, to));
  }

  /// Removes the chain (last edge first); returns the face that the removal
  /// of the closing edge left (the two faces merged).
  Face removeChain(std::vector<Halfedge>& chain)
  {
    Face merged;
    bool first = true;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it)
    {
      Grid.remove(*it);
      Face f = Arr.remove_edge(*it, true, true);
      if (first)
        merged = f;
      first = false;
    }
    chain.clear();
    return merged;
  }

  double faceArea(Face f) const
  {
    if (f->is_unbounded())
      return std::numeric_limits<double>::infinity();
    double a = ringArea(ringOf(f->outer_ccb()));
    for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h)
      a += ringArea(ringOf(*h));
    return std::abs(a);
  }

  /// Contacts that pass through vertex v (two of its edges belong to them).
  std::vector<int> contactsThrough(Vertex v) const
  {
    std::map<int, int> count;
    auto c = v->incident_halfedges();
    auto start = c;
    do
    {
      ++count[c->data().contact];
    } while (++c != start);
    std::vector<int> out;
    for (const auto& [contact, n] : count)
      if (contact >= 0 && n >= 2)
        out.push_back(contact);
    return out;
  }

  // ---------------------------------------------------------------- insertion

  ContactInsertion reject(const char* rule, std::string message) const
  {
    ContactInsertion r;
    r.accepted = false;
    r.rule = rule;
    r.message = std::move(message);
    return r;
  }

  bool touchesMap(const Polyline2& curve) const
  {
    for (const auto& p : curve)
      if (Bounds.contains(p))
        return true;
    const Point2 c[4] = { { Bounds.xmin, Bounds.ymin }, { Bounds.xmax, Bounds.ymin },
      { Bounds.xmax, Bounds.ymax }, { Bounds.xmin, Bounds.ymax } };
    for (std::size_t i = 0; i + 1 < curve.size(); ++i)
      for (int k = 0; k < 4; ++k)
        if (segmentsIntersect(curve[i], curve[i + 1], c[k], c[(k + 1) % 4]))
          return true;
    return false;
  }

  ContactInsertion insert(int stroke, const Polyline2& input, const std::string& rockName, Side side)
  {
    Polyline2 curve;
    for (const auto& p : input)
      if (curve.empty() || p != curve.back())
        curve.push_back(p);
    if (curve.size() < 2)
      return reject(ContactRule::OutsideMap, "the curve has fewer than two distinct points");
    if (!touchesMap(curve))
      return reject(ContactRule::OutsideMap, "no part of the curve lies inside the map");
    if (auto crossing = findSelfIntersection(curve, false))
    {
      // A loop drawn by hand often ends on or across its start: when the
      // crossing is within the closing tolerance of both ends, the overshoot
      // is trimmed and the curve is a closed loop (if it meets nothing).
      if (auto loop = closingOverlap(curve, *crossing))
      {
        std::vector<EPoint> loopPoints;
        for (const auto& p : *loop)
          loopPoints.push_back(exact(p));
        if (firstHits(loopPoints, true).empty())
          return insertLoop(stroke, *loop, rockName);
      }
      return reject(ContactRule::SelfIntersection,
        "the curve crosses itself (segments " + std::to_string(crossing->first) + " and " +
          std::to_string(crossing->second) + " of the smoothed curve)");
    }

    std::vector<EPoint> pts;
    pts.reserve(curve.size());
    for (const auto& p : curve)
      pts.push_back(exact(p));
    const std::vector<Hit> hits = firstHits(pts, false);
    if (hits.empty())
    {
      const double gap = (curve.front() - curve.back()).norm();
      if (curve.size() < 3)
        return reject(ContactRule::OpenCurve, "the curve meets no contact and is a single segment");
      if (gap > 0.02 * Bounds.diagonal())
        return reject(ContactRule::OpenCurve,
          "the curve meets no contact and is not closed (its ends are " + std::to_string(gap) +
            " apart, more than 2% of the map diagonal)");
      return insertLoop(stroke, curve, rockName);
    }
    if (hits.size() == 1)
      return reject(ContactRule::SingleIntersection,
        "the curve meets the contacts only once, so it closes no region");
    return insertPiece(stroke, pts, hits, rockName, side);
  }

  /// The closed loop of a curve whose only self-crossing (segments i < j) is
  /// near both of its ends (within 2% of the map diagonal along the curve).
  std::optional<Polyline2> closingOverlap(
    const Polyline2& curve, const std::pair<std::size_t, std::size_t>& crossing) const
  {
    const auto [i, j] = crossing;
    if (j <= i + 1 || j + 1 >= curve.size())
      return std::nullopt;
    const double tolerance = 0.02 * Bounds.diagonal();
    double head = 0.0, tail = 0.0;
    for (std::size_t k = 0; k < i; ++k)
      head += (curve[k + 1] - curve[k]).norm();
    for (std::size_t k = j + 1; k + 1 < curve.size(); ++k)
      tail += (curve[k + 1] - curve[k]).norm();
    if (head > tolerance || tail > tolerance || (curve.front() - curve.back()).norm() > tolerance)
      return std::nullopt;
    const auto x = segmentIntersectionPoint(curve[i], curve[i + 1], curve[j], curve[j + 1]);
    if (!x)
      return std::nullopt;
    Polyline2 loop;
    loop.push_back(*x);
    for (std::size_t k = i + 1; k <= j; ++k)
      if (curve[k] != loop.back())
        loop.push_back(curve[k]);
    if (loop.size() < 3 || findSelfIntersection(loop, true))
      return std::nullopt;
    return loop;
  }

  ContactInsertion insertLoop(int stroke, Polyline2 curve, const std::string& rockName)
  {
    if (curve.front() == curve.back())
      curve.pop_back();
    if (curve.size() < 3)
      return reject(ContactRule::OpenCurve, "the closed curve has fewer than three points");
    if (auto crossing = findSelfIntersection(curve, true))
      return reject(ContactRule::SelfIntersection,
        "the closed curve crosses itself where its ends meet");
    std::vector<EPoint> pts;
    for (const auto& p : curve)
      pts.push_back(exact(p));
    // The gap between the ends is closed by a segment; it must cross nothing.
    {
      std::vector<EPoint> gap = { pts.back(), pts.front() };
      if (!firstHits(gap, false).empty())
        return reject(ContactRule::OpenCurve,
          "the curve's ends are close but the gap between them crosses a contact");
    }
    Face outer = locateFace(curve.front());
    if (!inMap(outer))
      return reject(ContactRule::OutsideMap, "the closed curve lies outside the map");

    std::vector<Halfedge> chain;
    Halfedge h0 = Arr.insert_in_face_interior(Curve(pts[0], pts[1]), outer);
    if (h0->source()->point() != pts[0])
      h0 = h0->twin();
    chain.push_back(h0);
    setEdgeInfo(h0, HalfedgeInfo{ stroke, false, 0 }, HalfedgeInfo{ stroke, false, 0 });
    Grid.insert(h0);
    insertChain(stroke, h0->target(), pts.begin() + 2, pts.end(), h0->source(), chain);
    Halfedge last = chain.back();
    const bool ccw = ringArea(curve) > 0;
    Face inside = ccw ? last->face() : last->twin()->face();
    Face around = ccw ? last->twin()->face() : last->face();
    const FaceInfo original = around->data();
    inside->set_data(original);
    return finish(chain, {}, inside, original, {}, rockName, curve, true);
  }

  ContactInsertion insertPiece(int stroke, const std::vector<EPoint>& pts,
    const std::vector<Hit>& hits, const std::string& rockName, Side side)
  {
    // The piece between the first two intersections.
    std::vector<EPoint> piece;
    piece.push_back(hits[0].point);
    for (std::size_t k = hits[0].segment + 1; k <= hits[1].segment; ++k)
      if (pts[k] != piece.back())
        piece.push_back(pts[k]);
    if (piece.back() == hits[1].point)
      piece.pop_back();
    piece.push_back(hits[1].point);
    if (piece.size() < 2)
      return reject(ContactRule::SingleIntersection,
        "the curve meets the contacts only once, so it closes no region");
    const Point2 mid = 0.5 * (approx(piece[0]) + approx(piece[1]));
    if (!Bounds.containsStrictly(mid))
      return reject(ContactRule::OutsideMap,
        "the part between its first two intersections lies outside the map");

    // Only the first and last segments of the piece touch the graph (at their
    // outer ends); if either lies along an existing edge, the curve runs
    // along a contact there and closes no new region.
    for (std::size_t s : { std::size_t(0), piece.size() - 2 })
      if (onGraph(CGAL::midpoint(piece[s], piece[s + 1])))
        return reject(ContactRule::SingleIntersection,
          "the curve runs along an existing contact between its first two intersections, so "
          "it closes no new region");

    Polyline2 kept;
    for (const auto& p : piece)
      kept.push_back(approx(p));

    std::vector<SplitRecord> splits;
    Vertex v1 = vertexOnGraph(piece.front(), splits);
    Vertex v2 = vertexOnGraph(piece.back(), splits);
    std::set<int> truncated;
    for (Vertex v : { v1, v2 })
      for (int c : contactsThrough(v))
        truncated.insert(c);

    std::vector<Halfedge> chain;
    insertChain(stroke, v1, piece.begin() + 1, piece.end() - 1, v2, chain);
    Halfedge last = chain.back();

    Face left = last->face(), right = last->twin()->face();
    if (left == right)
    {
      removeChain(chain);
      for (auto it = splits.rbegin(); it != splits.rend(); ++it)
        undoSplit(*it);
      return reject(ContactRule::SingleIntersection,
        "the part between its first two intersections joins two separate contacts and "
        "closes no region");
    }
    // The face CGAL just created carries no rock yet; it inherits the old one.
    Face fresh = left->data().rock < 0 ? left : right;
    Face old = fresh == left ? right : left;
    const FaceInfo original = old->data();
    fresh->set_data(original);

    Face region;
    if (side == Side::Left)
      region = left;
    else if (side == Side::Right)
      region = right;
    else
      region = faceArea(left) <= faceArea(right) ? left : right;
    return finish(chain, splits, region, original, truncated, rockName, kept, false);
  }

  /// Labels the new region, checks the rules that need the split, and either
  /// keeps the insertion or undoes it completely.
  ContactInsertion finish(std::vector<Halfedge>& chain, const std::vector<SplitRecord>& splits,
    Face region, const FaceInfo& original, const std::set<int>& truncated,
    const std::string& rockName, const Polyline2& kept, bool loop)
  {
    Series.invalidate();
    const int rock = rockId(rockName);
    region->data().rock = rock;
    for (Halfedge h : chain)
    {
      if (h->face() == region)
        h->data().closing = true;
      else
        h->twin()->data().closing = true;
    }

    auto undo = [&](std::vector<int> newUnconformities, bool relabelled)
    {
      for (int c : newUnconformities)
        Series.unmarkUnconformity(c);
      Face restored = removeChain(chain);
      for (auto it = splits.rbegin(); it != splits.rend(); ++it)
        undoSplit(*it);
      restored->set_data(original);
      if (relabelled)
        Series.relabel(Arr);
    };

    // Rule 3: the new region must not border its own rock.
    bool adjacent = false;
    forBoundary(region,
      [&](Halfedge h)
      {
        Face n = h->twin()->face();
        if (inMap(n) && n->data().rock == rock)
          adjacent = true;
      });
    if (adjacent)
    {
      undo({}, false);
      return reject(ContactRule::RockAdjacentToItself,
        "the new region of rock \"" + rockName + "\" would border a region of the same rock");
    }

    std::vector<int> newUnconformities;
    for (int c : truncated)
      if (Series.markUnconformity(c))
        newUnconformities.push_back(c);
    if (!newUnconformities.empty())
    {
      Series.relabel(Arr);
      if (auto r = Series.rockInTwoSeries(-1))
      {
        const std::string name = RockNames[*r];
        undo(newUnconformities, true);
        return reject(ContactRule::RockInTwoSeries,
          "the new unconformity would put rock \"" + name + "\" in two series");
      }
    }
    else
    {
      Series.countRegion(rock, original.series, 1);
      if (auto r = Series.rockInTwoSeries(rock))
      {
        Series.countRegion(rock, original.series, -1);
        undo({}, false);
        return reject(ContactRule::RockInTwoSeries,
          "rock \"" + rockName + "\" already belongs to another series");
      }
    }
    ContactInsertion result;
    result.accepted = true;
    result.kept = kept;
    result.closedLoop = loop;
    if (loop)
      result.message = "closed curve: a new region of \"" + rockName + "\"";
    else
      result.message = "splits a region of \"" + RockNames[original.rock] + "\"; the new region is \"" +
        rockName + "\"";
    return result;
  }

  // ---------------------------------------------------------------- series

  const SeriesTree& tree() const { return Series.tree(Arr, RockNames); }
  int publicSeries(int label) const { return Series.publicSeries(Arr, RockNames, label); }
};

ContactGraph::ContactGraph(const Box2& bounds, const std::string& baseRock)
  : D(std::make_unique<Impl>(bounds, baseRock))
{
}

ContactGraph::ContactGraph(const ContactGraph& other)
  : D(std::make_unique<Impl>(*other.D))
{
}

ContactGraph& ContactGraph::operator=(const ContactGraph& other)
{
  if (this != &other)
    D = std::make_unique<Impl>(*other.D);
  return *this;
}

std::unique_ptr<ContactGraph> ContactGraph::clone() const
{
  return std::make_unique<ContactGraph>(*this);
}

ContactGraph::~ContactGraph() = default;

ContactInsertion ContactGraph::insertContact(
  int stroke, const Polyline2& curve, const std::string& rock, Side side)
{
  return D->insert(stroke, curve, rock, side);
}

const Box2& ContactGraph::bounds() const
{
  return D->Bounds;
}

std::vector<MapRegion> ContactGraph::regions() const
{
  std::vector<MapRegion> out;
  for (auto f = D->Arr.faces_begin(); f != D->Arr.faces_end(); ++f)
  {
    if (!inMap(f))
      continue;
    MapRegion region;
    region.rings.push_back(ringOf(f->outer_ccb()));
    for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h)
      region.rings.push_back(ringOf(*h));
    region.rock = D->RockNames[f->data().rock];
    region.series = D->publicSeries(f->data().series);
    region.area = D->faceArea(f);
    out.push_back(std::move(region));
  }
  return out;
}

std::vector<ContactCurve> ContactGraph::contacts() const
{
  std::vector<ContactCurve> out;
  std::set<const void*> done;
  auto key = [](Halfedge h)
  {
    const void* a = &*h;
    const void* b = &*h->twin();
    return std::min(a, b);
  };
  auto continuation = [](Halfedge h) -> std::optional<Halfedge>
  {
    // The edge after h (at its target) that continues the same contact.
    Vertex v = h->target();
    if (v->degree() != 2)
      return std::nullopt;
    Halfedge n = h->next();
    if (n->data().contact != h->data().contact)
      return std::nullopt;
    return n;
  };
  for (auto e = D->Arr.edges_begin(); e != D->Arr.edges_end(); ++e)
  {
    Halfedge h = e;
    if (h->data().contact < 0 || done.count(key(h)))
      continue;
    // Walk back to the start of the chain, then forward.
    Halfedge start = h;
    for (std::size_t guard = 0; guard < D->Arr.number_of_edges(); ++guard)
    {
      auto back = continuation(start->twin());
      if (!back || (*back)->twin() == h)
        break;
      start = (*back)->twin();
    }
    ContactCurve curve;
    curve.stroke = h->data().contact;
    curve.unconformity = D->Series.isUnconformity(curve.stroke);
    curve.points.push_back(approx(start->source()->point()));
    Halfedge cur = start;
    for (std::size_t guard = 0; guard <= D->Arr.number_of_edges(); ++guard)
    {
      done.insert(key(cur));
      curve.points.push_back(approx(cur->target()->point()));
      auto next = continuation(cur);
      if (!next || done.count(key(*next)))
        break;
      cur = *next;
    }
    out.push_back(std::move(curve));
  }
  return out;
}

std::vector<SeriesNode> ContactGraph::series() const
{
  return D->tree().nodes;
}

std::vector<std::string> ContactGraph::seriesErrors() const
{
  return D->tree().errors;
}

std::optional<ContactGraph::Location> ContactGraph::locate(const Point2& p) const
{
  Face f = D->locateFace(p);
  if (!inMap(f))
    return std::nullopt;
  return Location{ D->RockNames[f->data().rock], D->publicSeries(f->data().series) };
}

std::optional<ContactGraph::Location> ContactGraph::locateExactly(const Point2& p) const
{
  Face f = D->locateFaceExactly(p);
  if (!inMap(f))
    return std::nullopt;
  return Location{ D->RockNames[f->data().rock], D->publicSeries(f->data().series) };
}

std::optional<RayCrossing> ContactGraph::firstCrossing(
  const Point2& from, const Point2& direction) const
{
  if (!D->Bounds.contains(from) || direction.norm() == 0)
    return std::nullopt;
  Face start = D->locateFace(from);
  if (!inMap(start))
    return std::nullopt;
  const Point2 dir = direction.normalized();
  for (int k = 0; k < 16; ++k)
  {
    // A ray through a vertex is ambiguous; turn it by a hair and try again.
    const double a = 1e-7 * k * (k % 2 ? 1 : -1);
    const Point2 d(dir.x() * std::cos(a) - dir.y() * std::sin(a),
      dir.x() * std::sin(a) + dir.y() * std::cos(a));
    Halfedge h;
    EPoint q;
    bool degenerate = false;
    if (!D->shoot(from, d, h, q, degenerate))
    {
      if (degenerate)
        continue;
      return std::nullopt;
    }
    RayCrossing c;
    c.point = approx(q);
    c.distance = (c.point - from).norm();
    c.stroke = h->data().contact;
    Face near = D->faceOf(h, exact(from));
    Face beyond = near == h->face() ? h->twin()->face() : h->face();
    if (c.stroke < 0 || !inMap(beyond))
    {
      c.mapBoundary = true;
      return c;
    }
    c.unconformity = D->Series.isUnconformity(c.stroke);
    c.rock = D->RockNames[beyond->data().rock];
    c.series = D->publicSeries(beyond->data().series);
    return c;
  }
  return std::nullopt;
}

std::vector<std::pair<std::string, std::string>> ContactGraph::conformableNeighbours(
  int series) const
{
  std::set<std::pair<int, int>> pairs;
  for (auto e = D->Arr.edges_begin(); e != D->Arr.edges_end(); ++e)
  {
    const int c = e->data().contact;
    if (c < 0 || D->Series.isUnconformity(c))
      continue;
    Face a = e->face(), b = e->twin()->face();
    if (!inMap(a) || !inMap(b))
      continue;
    if (D->publicSeries(a->data().series) != series || a->data().series != b->data().series)
      continue;
    const int ra = a->data().rock, rb = b->data().rock;
    if (ra != rb)
      pairs.insert({ std::min(ra, rb), std::max(ra, rb) });
  }
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [a, b] : pairs)
    out.emplace_back(D->RockNames[a], D->RockNames[b]);
  return out;
}

std::size_t ContactGraph::edgeCount() const
{
  return D->Arr.number_of_edges();
}
}
