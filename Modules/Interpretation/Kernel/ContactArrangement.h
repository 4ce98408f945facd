// The planar arrangement under the contacts graph (ContactGraph.h): CGAL's
// arrangement of segments on exact constructions, each halfedge knowing its
// contact and whether it faces the region its contact closed, each face its
// rock and series label; and the conversions between its exact points and
// the map's double ones.
//
// (Internal to the interpretation kernel: not installed.)
#pragma once

#include "Geometry2.h"

#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace geosketch
{
namespace contacts
{
using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Traits = CGAL::Arr_segment_traits_2<K>;
using EPoint = K::Point_2;
using ESegment = K::Segment_2;

struct HalfedgeInfo
{
  int contact = -1;     // stroke index; -1 for the map boundary
  bool closing = false; // this halfedge faces the region its contact closed
  std::uint32_t visit = 0; // the last visit of the edge grid's queries (EdgeGrid.h)
  std::uint32_t index = 0; // its place in the arrangement's list while the graph is copied
};

struct FaceInfo
{
  int rock = -1;   // -1: not in the map (or a face CGAL just made)
  int series = -1; // the series label (SeriesLabels.h)
};

using Dcel = CGAL::Arr_extended_dcel<Traits, int, HalfedgeInfo, FaceInfo>;
using Arrangement = CGAL::Arrangement_2<Traits, Dcel>;
using Curve = Traits::X_monotone_curve_2;
using Halfedge = Arrangement::Halfedge_handle;
using Vertex = Arrangement::Vertex_handle;
using Face = Arrangement::Face_handle;

inline Point2 approx(const EPoint& p)
{
  // (From the point's interval approximation when it is tight, as
  // to_double of a lazy number is then, without making one for each
  // coordinate; otherwise to_double refines it.)
  const auto& interval = CGAL::approx(p);
  auto tight = [](const CGAL::Interval_nt<false>& i)
  { return i.inf() == i.sup() || i.sup() - i.inf() <= 1e-9 * std::max(std::abs(i.inf()), std::abs(i.sup())); };
  if (tight(interval.x()) && tight(interval.y()))
    return Point2(CGAL::to_double(interval.x()), CGAL::to_double(interval.y()));
  return Point2(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
}

inline EPoint exact(const Point2& p)
{
  return EPoint(p.x(), p.y());
}

inline ESegment segmentOf(Halfedge h)
{
  return ESegment(h->source()->point(), h->target()->point());
}

/// Calls fn(halfedge) for every halfedge on the boundary of face f (its
/// outer boundary, if bounded, then its holes).
template <typename F>
void forBoundary(Face f, F&& fn)
{
  auto walk = [&](auto start)
  {
    auto c = start;
    do
    {
      fn(Halfedge(c));
    } while (++c != start);
  };
  if (!f->is_unbounded())
    walk(f->outer_ccb());
  for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h)
    walk(*h);
}

/// Whether a face (a handle or an iterator, const or not) is a region of
/// the map: bounded, with a rock.
template <typename FaceHandle>
bool inMap(const FaceHandle& f)
{
  return !f->is_unbounded() && f->data().rock >= 0;
}
}
}
