#include "MapCanvas.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QResizeEvent>
#include <QTimer>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <QFont>
#include <QPolygonF>

namespace geosketch::studio
{
MapCanvas::MapCanvas(QWidget* parent)
  : QWidget(parent)
{
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setMinimumSize(320, 240);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void MapCanvas::setMap(const MapFrame& map)
{
  Map = map;
  fit();
}

void MapCanvas::fit()
{
  View.fit(Map.bounds, size());
  update();
}

void MapCanvas::setView(double mapUnitsPerPixel, const Point2& centre)
{
  View.show(mapUnitsPerPixel, centre, size());
  update();
}

void MapCanvas::setStrokes(const std::vector<Stroke>& strokes, const std::vector<bool>& accepted)
{
  Strokes = strokes;
  Accepted = accepted;
  Accepted.resize(Strokes.size(), true);
  update();
}

void MapCanvas::setBackground(const QImage& image, const Box2& extent)
{
  Background = image;
  BackgroundExtent = extent;
  update();
}

void MapCanvas::setStructures(
  const std::vector<Structure>& structures, const std::vector<int>& drawnFrom, const std::vector<bool>& dipMissing)
{
  Structures = structures;
  DipMissing = dipMissing;
  DipMissing.resize(Structures.size(), false);
  Faint.assign(Strokes.size(), false);
  for (int i : drawnFrom)
    if (i >= 0)
    {
      if (static_cast<std::size_t>(i) >= Faint.size())
        Faint.resize(static_cast<std::size_t>(i) + 1, false);
      Faint[static_cast<std::size_t>(i)] = true;
    }
  update();
}

int MapCanvas::structureAt(const QPointF& at) const
{
  int best = -1;
  double nearest = 20.0;
  for (std::size_t k = 0; k < Structures.size(); ++k)
  {
    const Structure& s = Structures[k];
    std::vector<QPointF> places;
    if (s.trace.empty())
      places.push_back(toWidget(s.at));
    for (const Point2& p : s.trace)
      places.push_back(toWidget(p));
    for (std::size_t i = 0; i < places.size(); ++i)
    {
      // (The distance to the trace's segments, or to the symbol's point.)
      const QPointF a = places[i], b = i + 1 < places.size() ? places[i + 1] : places[i];
      const QPointF ab = b - a;
      const double l2 = QPointF::dotProduct(ab, ab);
      const double t = l2 > 0 ? std::clamp(QPointF::dotProduct(at - a, ab) / l2, 0.0, 1.0) : 0.0;
      const QPointF d = at - (a + t * ab);
      const double distance = std::hypot(d.x(), d.y());
      if (distance < nearest)
        nearest = distance, best = static_cast<int>(k);
    }
  }
  return best;
}

void MapCanvas::mouseDoubleClickEvent(QMouseEvent* event)
{
  if (event->button() != Qt::LeftButton)
    return;
  // (The press before it began a stroke of one point: no stroke.)
  Drawing = false;
  Current = Stroke();
  if (const int k = structureAt(event->localPos()); k >= 0)
    Q_EMIT structureActivated(k);
  update();
}

void MapCanvas::drawStructure(QPainter& painter, const Structure& s, bool dipMissing) const
{
  // Sizes in pixels, whatever the zoom, as a map's symbols are printed.
  constexpr double L = 14.0;
  const QColor ink = isFault(s.type) ? QColor(200, 20, 20) : QColor(20, 60, 190);
  painter.setPen(QPen(ink, 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  painter.setBrush(ink);
  QFont font = painter.font();
  font.setPixelSize(13);
  font.setBold(true);
  painter.setFont(font);
  // A direction on the map (x east, y north) as one on the widget (y down).
  auto screen = [](const Point2& d) { return QPointF(d.x(), -d.y()); };
  auto unit = [](const QPointF& v)
  {
    const double n = std::hypot(v.x(), v.y());
    return n > 0 ? v / n : QPointF(1, 0);
  };
  auto arrow = [&](const QPointF& from, const QPointF& to)
  {
    painter.drawLine(from, to);
    const QPointF d = unit(to - from), n(-d.y(), d.x());
    const QPolygonF head({ to, to - 6 * d + 3.5 * n, to - 6 * d - 3.5 * n });
    painter.drawPolygon(head);
  };
  auto dipText = [&](const QPointF& at, double dip)
  {
    painter.drawText(at + QPointF(4, -4), dipMissing ? QStringLiteral("?") : QString::number(static_cast<int>(std::lround(dip))));
  };

  if (s.type == StructureType::DipStrike)
  {
    const QPointF c = toWidget(s.at);
    const double az = s.dipDirection * M_PI / 180.0;
    const QPointF dip = unit(screen(Point2(std::sin(az), std::cos(az))));
    const QPointF strike(-dip.y(), dip.x());
    painter.drawLine(c - L * strike, c + L * strike);
    painter.drawLine(c, c + 0.5 * L * dip);
    dipText(c + 0.6 * L * dip, s.dip);
    return;
  }
  if (s.type == StructureType::Dome || s.type == StructureType::Basin)
  {
    const QPointF c = toWidget(s.at);
    const bool out = s.type == StructureType::Dome;
    for (const QPointF d : { QPointF(1, 0), QPointF(-1, 0), QPointF(0, 1), QPointF(0, -1) })
      out ? arrow(c + 0.2 * L * d, c + L * d) : arrow(c + L * d, c + 0.2 * L * d);
    return;
  }
  if (s.trace.size() < 2)
    return;
  QPolygonF trace;
  for (const Point2& p : s.trace)
    trace << toWidget(p);
  painter.setBrush(Qt::NoBrush);
  painter.drawPolyline(trace);
  painter.setBrush(ink);
  // The middle of the trace and its direction there.
  double length = 0;
  for (int i = 1; i < trace.size(); ++i)
    length += std::hypot(trace[i].x() - trace[i - 1].x(), trace[i].y() - trace[i - 1].y());
  auto along = [&](double t, QPointF& at, QPointF& direction)
  {
    double run = 0;
    for (int i = 1; i < trace.size(); ++i)
    {
      const QPointF d = trace[i] - trace[i - 1];
      const double l = std::hypot(d.x(), d.y());
      if (run + l >= t || i + 1 == trace.size())
      {
        const double f = l > 0 ? std::clamp((t - run) / l, 0.0, 1.0) : 0.0;
        at = trace[i - 1] + f * d;
        direction = unit(d);
        return;
      }
      run += l;
    }
  };
  QPointF mid, dir;
  along(0.5 * length, mid, dir);
  // The left of the drawing direction on the widget (y down): (d.y, -d.x).
  const QPointF left(dir.y(), -dir.x());
  if (s.type == StructureType::Anticline || s.type == StructureType::Syncline)
  {
    const bool out = s.type == StructureType::Anticline;
    for (const QPointF side : { left, -left })
      out ? arrow(mid + 0.2 * L * side, mid + L * side) : arrow(mid + L * side, mid + 0.2 * L * side);
    return;
  }
  // Faults: marks on the hanging wall every 40 px (ticks for a normal
  // fault, teeth for a reverse one), the dip at the middle.
  const QPointF wall = s.hangingWall == Side::Right ? -left : left;
  const int marks = std::max(1, static_cast<int>(length / 40.0));
  for (int k = 0; k < marks; ++k)
  {
    QPointF at, d;
    along((k + 0.5) * length / marks, at, d);
    const QPointF w = s.hangingWall == Side::Right ? QPointF(-d.y(), d.x()) : QPointF(d.y(), -d.x());
    if (s.type == StructureType::NormalFault)
      painter.drawLine(at, at + 0.5 * L * w);
    else
      painter.drawPolygon(QPolygonF({ at - 0.3 * L * d, at + 0.3 * L * d, at + 0.45 * L * w }));
  }
  if (s.dip > 0 || dipMissing)
    dipText(mid + 0.6 * L * wall, s.dip);
}

void MapCanvas::flash(int index)
{
  Flashing = index;
  update();
  QTimer::singleShot(600, this,
    [this, index]
    {
      if (Flashing == index)
        Flashing = -1;
      update();
    });
}

void MapCanvas::setPen(Pen pen)
{
  CurrentPen = pen;
}

QPointF MapCanvas::toWidget(const Point2& p) const
{
  return View.toWidget(p);
}

Point2 MapCanvas::toMap(const QPointF& w) const
{
  return View.toPlane(w);
}

QColor MapCanvas::penColor(Pen pen)
{
  switch (pen)
  {
    case Pen::Contact: return QColor(20, 20, 20);
    case Pen::Symbol: return QColor(30, 90, 220);
    case Pen::Base: return QColor(210, 30, 30);
    case Pen::Angle: return QColor(0, 140, 60);
    case Pen::Cut: return QColor(230, 130, 0);
  }
  return Qt::black;
}

void MapCanvas::paintEvent(QPaintEvent*)
{
  QPainter painter(this);
  painter.fillRect(rect(), QColor(235, 235, 230));
  painter.setRenderHint(QPainter::Antialiasing);
  const Box2& b = Map.bounds;
  const QRectF box(toWidget(Point2(b.xmin, b.ymax)), toWidget(Point2(b.xmax, b.ymin)));
  painter.fillRect(box, Qt::white);
  if (!Background.isNull())
  {
    const Box2& e = BackgroundExtent;
    painter.drawImage(QRectF(toWidget(Point2(e.xmin, e.ymax)), toWidget(Point2(e.xmax, e.ymin))), Background);
  }
  painter.setPen(QPen(QColor(60, 60, 60), 2));
  painter.drawRect(box);
  auto drawStroke = [&](const Stroke& s, bool accepted, bool flashing)
  {
    if (s.points.size() < 2)
      return;
    QPainterPath path(toWidget(s.points.front()));
    for (std::size_t i = 1; i < s.points.size(); ++i)
      path.lineTo(toWidget(s.points[i]));
    QPen pen(flashing ? QColor(255, 0, 0) : penColor(s.pen), flashing ? 5 : 2);
    if (!accepted)
      pen.setStyle(Qt::DashLine);
    pen.setCapStyle(Qt::RoundCap);
    pen.setJoinStyle(Qt::RoundJoin);
    painter.setPen(pen);
    painter.drawPath(path);
  };
  for (std::size_t i = 0; i < Strokes.size(); ++i)
  {
    const bool faint = i < Faint.size() && Faint[i];
    painter.setOpacity(faint ? 0.3 : 1.0);
    drawStroke(Strokes[i], Accepted[i], static_cast<int>(i) == Flashing);
  }
  painter.setOpacity(1.0);
  for (std::size_t k = 0; k < Structures.size(); ++k)
    drawStructure(painter, Structures[k], DipMissing[k]);
  if (Drawing)
    drawStroke(Current, true, false);
}

void MapCanvas::addPoint(const QPointF& at, unsigned long timestamp)
{
  const Point2 p = toMap(at);
  if (!Current.points.empty() && p == Current.points.back())
    return; // (the same place again)
  Current.points.push_back(p);
  // (An event stamped before the first stroke, from another source of
  // events, counts as its start.)
  Current.time.push_back(std::max(0.0, 1e-3 * (static_cast<double>(timestamp) - static_cast<double>(FirstTimestamp))));
}

void MapCanvas::mousePressEvent(QMouseEvent* event)
{
  if (event->button() == Qt::MiddleButton)
  {
    Panning = true;
    PanFrom = event->localPos();
    return;
  }
  if (event->button() != Qt::LeftButton)
    return;
  Drawing = true;
  Current = Stroke();
  Current.pen = CurrentPen;
  Current.zoom = View.unitsPerPixel();
  if (CurrentPen == Pen::Contact)
  {
    Current.rock = CurrentRock;
    Current.side = CurrentSide;
  }
  if (CurrentPen == Pen::Symbol || CurrentPen == Pen::Base)
    Current.group = CurrentGroup;
  if (!Started)
  {
    // (Times run from the first stroke, across strokes: a pause between
    // them is what ends a symbol, map-sketch.md.)
    FirstTimestamp = event->timestamp();
    Started = true;
  }
  addPoint(event->localPos(), event->timestamp());
  update();
}

void MapCanvas::mouseMoveEvent(QMouseEvent* event)
{
  if (Panning)
  {
    const QPointF d = event->localPos() - PanFrom;
    PanFrom = event->localPos();
    View.pan(d);
    update();
    return;
  }
  if (!Drawing)
    return;
  addPoint(event->localPos(), event->timestamp());
  update();
}

void MapCanvas::mouseReleaseEvent(QMouseEvent* event)
{
  if (event->button() == Qt::MiddleButton)
  {
    Panning = false;
    return;
  }
  if (event->button() != Qt::LeftButton || !Drawing)
    return;
  addPoint(event->localPos(), event->timestamp());
  Drawing = false;
  update();
  if (Current.points.size() >= 2)
  {
    // (Times that do not increase, from events of one timestamp, dropped.)
    for (std::size_t i = 1; i < Current.time.size(); ++i)
      Current.time[i] = std::max(Current.time[i], Current.time[i - 1]);
    Q_EMIT strokeDrawn(Current);
  }
}

void MapCanvas::wheelEvent(QWheelEvent* event)
{
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0)
    return;
  View.zoom(event->position(), steps);
  update();
}

void MapCanvas::keyPressEvent(QKeyEvent* event)
{
  if (event->key() == Qt::Key_Escape && Drawing)
  {
    Drawing = false;
    Current = Stroke();
    update();
    return;
  }
  QWidget::keyPressEvent(event);
}

void MapCanvas::resizeEvent(QResizeEvent* event)
{
  View.resized(event->oldSize().isValid() ? event->oldSize() : size(), size(), Map.bounds);
}
}
