#include "ProjectedDrawings.h"

#include "RockColors.h"

#include <cmath>

namespace geosketch
{
std::vector<DrawnLine> projectDrawings(const LayerCakeModel& model)
{
  const double w = model.frame.width, h = model.frame.height, d = model.frame.depth;
  const double lift = 1e-3 * std::sqrt(w * w + h * h + d * d);
  std::vector<DrawnLine> lines;
  for (const ProjectedDrawing& drawing : model.drawings)
  {
    Box2 face{ 0, 0, w, h };
    if (drawing.view == DrawView::Top)
      face = { 0, 0, w, d };
    else if (drawing.view == DrawView::Side)
      face = { 0, 0, d, h };
    auto place = [&](const Point2& p) -> Point3 {
      switch (drawing.view)
      {
        case DrawView::Top:
          return { p.x(), h + lift, p.y() };
        case DrawView::Front:
          return { p.x(), p.y(), d + lift };
        case DrawView::Side:
          break;
      }
      return { w + lift, p.y(), p.x() };
    };
    DrawnLine line;
    line.stroke = drawing.stroke;
    const auto rgb = parseHexColor(drawing.color);
    line.color = rgb ? *rgb : Rgb{ 0, 0, 0 };
    line.width = drawing.width;
    auto flush = [&]() {
      if (line.points.size() >= 2)
        lines.push_back(line);
      line.points.clear();
    };
    const Polyline2& p = drawing.points;
    for (std::size_t i = 1; i < p.size(); ++i)
    {
      double t0 = 0, t1 = 1;
      if (!clipSegment(face, p[i - 1], p[i], t0, t1))
      {
        flush();
        continue;
      }
      const Point3 a = place(p[i - 1] + t0 * (p[i] - p[i - 1])), b = place(p[i - 1] + t1 * (p[i] - p[i - 1]));
      if (line.points.empty() || (line.points.back() - a).norm() > 0)
      {
        flush();
        line.points.push_back(a);
      }
      line.points.push_back(b);
      if (t1 < 1)
        flush();
    }
    flush();
  }
  return lines;
}
}
