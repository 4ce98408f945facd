#include "EdgeGrid.h"

#include <stdexcept>

namespace geosketch
{
namespace contacts
{
EdgeGrid::EdgeGrid(const Box2& box)
  : Box(box)
{
  const double larger = std::max(box.width(), box.height());
  CellSize = larger / 256.0;
  if (!(CellSize > 0) || !std::isfinite(CellSize))
    throw std::invalid_argument("contacts graph: the map rectangle is empty or not finite");
  NX = std::clamp(static_cast<int>(std::ceil(std::min(256.0, box.width() / CellSize))), 1, 256);
  NY = std::clamp(static_cast<int>(std::ceil(std::min(256.0, box.height() / CellSize))), 1, 256);
  Slot.assign(static_cast<std::size_t>(NX) * NY, 0);
}

void EdgeGrid::insert(Halfedge h)
{
  forCells(bboxOf(h), [&](std::size_t c) { listFor(c).push_back(h); });
}

void EdgeGrid::remove(Halfedge h)
{
  Halfedge t = h->twin();
  forCells(bboxOf(h),
    [&](std::size_t c)
    {
      if (Slot[c] == 0)
        return;
      std::vector<Halfedge>& cell = Lists[Slot[c] - 1];
      for (std::size_t i = 0; i < cell.size(); ++i)
        if (cell[i] == h || cell[i] == t)
        {
          cell[i] = cell.back();
          cell.pop_back();
          return;
        }
    });
}

EdgeGrid::Rect EdgeGrid::bboxOf(Halfedge h)
{
  const Point2 a = approx(h->source()->point()), b = approx(h->target()->point());
  return { std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::max(a.x(), b.x()), std::max(a.y(), b.y()) };
}
}
}
