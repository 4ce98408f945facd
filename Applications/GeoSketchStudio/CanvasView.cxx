#include "CanvasView.h"

#include <algorithm>
#include <cmath>

namespace geosketch::studio
{
void CanvasView::fit(const Box2& b, const QSize& size)
{
  const double w = std::max(1, size.width() - 40), h = std::max(1, size.height() - 40);
  const double dx = std::max(b.width(), 1e-12), dy = std::max(b.height(), 1e-12);
  Scale = std::max(dx / w, dy / h);
  // Centred: the box's centre at the widget's.
  const Point2 centre(0.5 * (b.xmin + b.xmax), 0.5 * (b.ymin + b.ymax));
  Origin = Point2(centre.x() - 0.5 * size.width() * Scale, centre.y() + 0.5 * size.height() * Scale);
  Moved = false;
}

void CanvasView::show(double unitsPerPixel, const Point2& centre, const QSize& size)
{
  Scale = unitsPerPixel;
  Origin = Point2(centre.x() - 0.5 * size.width() * Scale, centre.y() + 0.5 * size.height() * Scale);
  Moved = true;
}

void CanvasView::zoom(const QPointF& at, double steps)
{
  const Point2 fixed = toPlane(at);
  Scale *= std::pow(0.8, steps);
  Origin = Point2(fixed.x() - at.x() * Scale, fixed.y() + at.y() * Scale);
  Moved = true;
}

void CanvasView::pan(const QPointF& d)
{
  Origin -= Point2(d.x() * Scale, -d.y() * Scale);
  Moved = true;
}

void CanvasView::resized(const QSize& before, const QSize& now, const Box2& box)
{
  if (!Moved)
    return fit(box, now);
  const Point2 centre = toPlane(QPointF(0.5 * before.width(), 0.5 * before.height()));
  show(Scale, centre, now);
}
}
