// How a canvas of GeoSketch Studio shows its plane (a map, a section or a
// face of a section's block; y up): plane units per pixel and the plane
// point at the widget's top left. Fitted to the plane's box, with a margin,
// until the user zooms (the wheel, about the cursor) or pans (a
// middle-button drag); after that a resize keeps the zoom and the point at
// the centre.
#pragma once

#include "Geometry2.h"

#include <QPointF>
#include <QSize>

namespace geosketch::studio
{
class CanvasView
{
public:
  /// Shows all of `box` in a widget of `size`, centred.
  void fit(const Box2& box, const QSize& size);
  /// Shows the plane at `unitsPerPixel`, `centre` in the middle.
  void show(double unitsPerPixel, const Point2& centre, const QSize& size);
  /// The wheel turned by `steps` notches (120ths of angleDelta) at `at`:
  /// the point under the cursor stays there.
  void zoom(const QPointF& at, double steps);
  /// The view dragged by `delta` pixels.
  void pan(const QPointF& delta);
  /// The widget resized from `before` to `now`: refitted to `box` until the
  /// view was moved.
  void resized(const QSize& before, const QSize& now, const Box2& box);

  QPointF toWidget(const Point2& p) const
  {
    return QPointF((p.x() - Origin.x()) / Scale, (Origin.y() - p.y()) / Scale);
  }
  Point2 toPlane(const QPointF& w) const { return Point2(Origin.x() + w.x() * Scale, Origin.y() - w.y() * Scale); }
  double unitsPerPixel() const { return Scale; }
  bool moved() const { return Moved; }

private:
  double Scale = 1.0;
  Point2 Origin{ 0, 0 };
  bool Moved = false;
};
}
