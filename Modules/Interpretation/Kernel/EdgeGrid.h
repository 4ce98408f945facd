// A uniform grid of the contacts graph's edges over the map rectangle
// (ContactGraph.h): finding a stroke's crossings, locating a point by ray
// shooting and splitting an edge cost time in the cells they pass, not in
// the whole map.
//
// - At most 256 cells along the longer side of the map, square; each edge
//   is listed once in every cell its bounding box overlaps (through one of
//   its halfedges), with one cell of slack for the rounding of exact
//   coordinates. A cell where no edge was ever listed costs 4 bytes (most
//   of a map's 65 536 cells), so that a copy of the graph is small.
// - A query stamps the edges it has seen (HalfedgeInfo::visit), so that an
//   edge listed in many cells is seen once per query.
// - The cells along a segment are walked in order from its start, each
//   with the parameter where the segment leaves it, so that a ray can stop
//   at the first cell past its nearest hit.
//
// (Internal to the interpretation kernel: not installed.)
#pragma once

#include "ContactArrangement.h"

#include "Geometry2.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace geosketch
{
namespace contacts
{
class EdgeGrid
{
public:
  /// Throws std::invalid_argument for a rectangle that is empty or not
  /// finite.
  explicit EdgeGrid(const Box2& box);

  /// Lists the edge of h in the cells its bounding box overlaps.
  void insert(Halfedge h);
  /// Removes the edge of h (listed through h or its twin) from its cells.
  void remove(Halfedge h);

  /// Calls f(halfedge) once for every edge whose cells overlap the box.
  template <typename F>
  void visit(double x0, double y0, double x1, double y1, F&& f) const
  {
    const std::uint32_t stamp = ++Stamp;
    forCells({ x0, y0, x1, y1 },
      [&](std::size_t c)
      {
        for (Halfedge h : listOf(c))
        {
          if (h->data().visit == stamp)
            continue;
          h->data().visit = stamp;
          f(h);
        }
      });
  }

  /// Walks the cells crossed by the segment from a to b in order, calling
  /// f(cellEntries, tExit) where tExit is the parameter (0..1) at which the
  /// segment leaves the cell. f returns false to stop.
  template <typename F>
  void walk(const Point2& a, const Point2& b, F&& f) const
  {
    walkCells(a, b, [&](int i, int j, double exitT) { return f(cell(i, j), exitT); });
  }

  /// The same walk as f(i, j, tExit) for cell (i, j).
  template <typename F>
  void walkCells(const Point2& a, const Point2& b, F&& f) const
  {
    double t0, t1;
    if (!clipSegment(Box, a, b, t0, t1))
      return;
    const Point2 d = b - a;
    const Point2 start = a + t0 * d;
    int i = cellX(start.x()), j = cellY(start.y());
    const int stepX = d.x() > 0 ? 1 : (d.x() < 0 ? -1 : 0);
    const int stepY = d.y() > 0 ? 1 : (d.y() < 0 ? -1 : 0);
    auto boundaryT = [&](int cell, int step, double origin, double delta, double lo)
    {
      if (step == 0)
        return std::numeric_limits<double>::infinity();
      const double edge = lo + (cell + (step > 0 ? 1 : 0)) * CellSize;
      return (edge - origin) / delta;
    };
    double tx = boundaryT(i, stepX, a.x(), d.x(), Box.xmin);
    double ty = boundaryT(j, stepY, a.y(), d.y(), Box.ymin);
    const double dtx = stepX ? CellSize / std::abs(d.x()) : 0.0;
    const double dty = stepY ? CellSize / std::abs(d.y()) : 0.0;
    for (int guard = 0; guard < 4 * (NX + NY) + 8; ++guard)
    {
      const double exitT = std::min({ tx, ty, t1 });
      if (!f(i, j, exitT) || exitT >= t1)
        return;
      if (tx < ty)
      {
        i += stepX;
        tx += dtx;
      }
      else
      {
        j += stepY;
        ty += dty;
      }
      if (i < 0 || j < 0 || i >= NX || j >= NY)
        return;
    }
  }

  /// A fresh stamp, for a query that walks the cells itself.
  std::uint32_t nextStamp() const { return ++Stamp; }

  /// The same grid (cells, their order, the stamp) with every halfedge h
  /// listed as newHandle(h): the grid of a copy of the arrangement.
  template <typename F>
  EdgeGrid translated(F&& newHandle) const
  {
    EdgeGrid copy(*this, NoCells{});
    copy.Slot = Slot;
    copy.Lists = Lists;
    for (std::vector<Halfedge>& list : copy.Lists)
      for (Halfedge& h : list)
        h = newHandle(h);
    return copy;
  }

  int columns() const { return NX; }
  int rows() const { return NY; }
  double cellSize() const { return CellSize; }
  /// The halfedges listed in cell (i, j) (0 <= i < columns(), 0 <= j < rows()).
  const std::vector<Halfedge>& cell(int i, int j) const { return listOf(static_cast<std::size_t>(j) * NX + i); }

private:
  struct Rect
  {
    double x0, y0, x1, y1;
  };
  struct NoCells
  {
  };
  /// The geometry and the stamp of `other`, no cells.
  EdgeGrid(const EdgeGrid& other, NoCells)
    : Box(other.Box)
    , CellSize(other.CellSize)
    , NX(other.NX)
    , NY(other.NY)
    , Stamp(other.Stamp)
  {
  }

  static Rect bboxOf(Halfedge h);

  /// The halfedges of cell c (j * NX + i).
  const std::vector<Halfedge>& listOf(std::size_t c) const
  {
    const std::uint32_t k = Slot[c];
    return k == 0 ? NoHalfedges : Lists[k - 1];
  }
  /// The list of cell c, made if it has none.
  std::vector<Halfedge>& listFor(std::size_t c)
  {
    if (Slot[c] == 0)
    {
      Lists.emplace_back();
      Slot[c] = static_cast<std::uint32_t>(Lists.size());
    }
    return Lists[Slot[c] - 1];
  }

  int cellX(double x) const
  {
    return std::clamp(static_cast<int>(std::floor((x - Box.xmin) / CellSize)), 0, NX - 1);
  }
  int cellY(double y) const
  {
    return std::clamp(static_cast<int>(std::floor((y - Box.ymin) / CellSize)), 0, NY - 1);
  }

  /// Calls f(c) for every cell c that the rectangle overlaps.
  template <typename F>
  void forCells(const Rect& r, F&& f) const
  {
    if (r.x1 < Box.xmin - CellSize || r.x0 > Box.xmax + CellSize || r.y1 < Box.ymin - CellSize ||
      r.y0 > Box.ymax + CellSize)
      return;
    // One cell of slack on each side absorbs rounding of exact coordinates.
    const int i0 = cellX(r.x0 - 1e-9 * CellSize), i1 = cellX(r.x1 + 1e-9 * CellSize);
    const int j0 = cellY(r.y0 - 1e-9 * CellSize), j1 = cellY(r.y1 + 1e-9 * CellSize);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        f(static_cast<std::size_t>(j) * NX + i);
  }

  Box2 Box;
  double CellSize = 1.0;
  int NX = 1, NY = 1;
  std::vector<std::uint32_t> Slot;         // per cell: 0 (no list yet) or 1 + its list's index
  std::vector<std::vector<Halfedge>> Lists; // the cells' lists
  inline static const std::vector<Halfedge> NoHalfedges{};
  mutable std::uint32_t Stamp = 0;
};
}
}
