#include "SectionCanvas.h"

#include "LithologyPatterns.h"
#include "RockColors.h"
#include "SectionCurves.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPolygonF>
#include <QResizeEvent>
#include <QTimer>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <limits>

namespace geosketch::studio
{
namespace
{
/// How near (pixels) a click picks a boundary.
constexpr double PickDistance = 8.0;

double distanceToLine(const QPolygonF& line, const QPointF& at)
{
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i + 1 < line.size() || (i == 0 && line.size() == 1); ++i)
  {
    const QPointF a = line[i], b = i + 1 < line.size() ? line[i + 1] : line[i];
    const QPointF ab = b - a;
    const double l2 = QPointF::dotProduct(ab, ab);
    const double t = l2 > 0 ? std::clamp(QPointF::dotProduct(at - a, ab) / l2, 0.0, 1.0) : 0.0;
    const QPointF d = at - (a + t * ab);
    best = std::min(best, std::hypot(d.x(), d.y()));
  }
  return best;
}

QColor toQColor(const std::array<double, 3>& rgb, double alpha = 1.0)
{
  return QColor::fromRgbF(std::clamp(rgb[0], 0.0, 1.0), std::clamp(rgb[1], 0.0, 1.0), std::clamp(rgb[2], 0.0, 1.0),
    std::clamp(alpha, 0.0, 1.0));
}
}

SectionCanvas::SectionCanvas(QWidget* parent)
  : QWidget(parent)
{
  qRegisterMetaType<geosketch::SectionStroke>();
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setMinimumSize(320, 200);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void SectionCanvas::setSection(const SectionFrame& frame)
{
  Frame = frame;
  clearSelection();
  PendingFault.reset();
  PendingGuide.reset();
  Waiting.clear();
  WaitingFace.clear();
  fit();
}

void SectionCanvas::setSketch(
  std::shared_ptr<const SectionDocument> document, std::shared_ptr<const LayerCakeModel> model, bool upToDate)
{
  Document = std::move(document);
  Model = std::move(model);
  if (upToDate)
  {
    Waiting.clear();
    WaitingFace.clear();
  }
  // (A selection the change took away goes.)
  const int boundaries = Model ? static_cast<int>(Model->boundaries.size()) : 0;
  SelectedBoundaries.erase(std::remove_if(SelectedBoundaries.begin(), SelectedBoundaries.end(),
                             [&](int k) { return k >= boundaries; }),
    SelectedBoundaries.end());
  if (SelectedLayer >= boundaries + 1)
    SelectedLayer = -1;
  update();
}

void SectionCanvas::setBackground(const QImage& image, const Box2& extent)
{
  Background = image;
  BackgroundExtent = extent;
  update();
}

void SectionCanvas::flash(int index)
{
  Flashing = index;
  update();
  QTimer::singleShot(700, this,
    [this, index]
    {
      if (Flashing == index)
        Flashing = -1;
      update();
    });
}

void SectionCanvas::setPen(SectionPen pen)
{
  if (pen == CurrentPen)
    return;
  if (PendingGuide)
    finishTexture();
  PendingFault.reset();
  Drawing = false;
  const bool refit = (CurrentPen == SectionPen::Draw) != (pen == SectionPen::Draw) && Face != DrawView::Front;
  CurrentPen = pen;
  if (refit)
    fit();
  update();
  Q_EMIT stateChanged();
}

void SectionCanvas::setFace(DrawView face)
{
  if (face == Face)
    return;
  Face = face;
  Drawing = false;
  if (CurrentPen == SectionPen::Draw)
    fit();
  update();
}

void SectionCanvas::clearSelection()
{
  SelectedBoundaries.clear();
  SelectedLayer = -1;
  update();
  Q_EMIT stateChanged();
}

QString SectionCanvas::waitingFor() const
{
  if (PendingFault)
    return tr("Now draw the force: a vector on one side of the fault (toward it: reverse, away from it: normal); Esc drops the fault");
  if (PendingGuide)
    return tr("Draw a second guide to squeeze the texture between the two, or press Enter to follow this one");
  return QString();
}

// --- Coordinates -----------------------------------------------------------

Box2 SectionCanvas::faceBox() const
{
  // The face's plane, y up on screen: front (x, y); top (x, -z), the front
  // edge below; side (-z, y), the front edge on the left.
  const DrawView face = CurrentPen == SectionPen::Draw ? Face : DrawView::Front;
  switch (face)
  {
    case DrawView::Top:
      return Box2{ 0, -Frame.depth, Frame.width, 0 };
    case DrawView::Side:
      return Box2{ -Frame.depth, 0, 0, Frame.height };
    case DrawView::Front:
      break;
  }
  return Box2{ 0, 0, Frame.width, Frame.height };
}

Point2 SectionCanvas::toPlane(const Point2& p) const
{
  const DrawView face = CurrentPen == SectionPen::Draw ? Face : DrawView::Front;
  if (face == DrawView::Top)
    return Point2(p.x(), -p.y());
  if (face == DrawView::Side)
    return Point2(-p.x(), p.y());
  return p;
}

Point2 SectionCanvas::fromPlane(const Point2& p) const
{
  return toPlane(p); // (each face's map is its own inverse)
}

QPointF SectionCanvas::toWidget(const Point2& p) const
{
  return View.toWidget(toPlane(p));
}

Point2 SectionCanvas::toFace(const QPointF& w) const
{
  return fromPlane(View.toPlane(w));
}

QPolygonF SectionCanvas::widgetLine(const Polyline2& points) const
{
  QPolygonF line;
  for (const Point2& p : points)
    line << toWidget(p);
  return line;
}

void SectionCanvas::fit()
{
  View.fit(faceBox(), size());
  update();
}

// --- Layers ----------------------------------------------------------------

QColor SectionCanvas::layerColor(int layer) const
{
  SectionLayer look;
  if (Document && layer >= 0 && layer < static_cast<int>(Document->layers.size()))
    look = Document->layers[static_cast<std::size_t>(layer)];
  std::array<double, 3> rgb = defaultLayerColor(look.pattern ? &*look.pattern : nullptr, layer);
  if (look.color)
    if (const auto parsed = parseHexColor(*look.color))
      rgb = *parsed;
  return toQColor(rgb, look.opacity);
}

QBrush SectionCanvas::layerBrush(int layer) const
{
  const QColor color = layerColor(layer);
  if (!Document || layer < 0 || layer >= static_cast<int>(Document->layers.size()) ||
    !Document->layers[static_cast<std::size_t>(layer)].pattern)
    return QBrush(color);
  const std::string& pattern = *Document->layers[static_cast<std::size_t>(layer)].pattern;
  const std::string key = pattern + color.name(QColor::HexArgb).toStdString();
  auto found = Patterns.find(key);
  if (found == Patterns.end())
  {
    QBrush brush(color);
    try
    {
      const PatternImage tile = lithologyPattern(pattern, { color.redF(), color.greenF(), color.blueF() }, 64);
      QImage image(tile.size, tile.size, QImage::Format_ARGB32);
      for (int y = 0; y < tile.size; ++y)
        for (int x = 0; x < tile.size; ++x)
        {
          const auto rgb = tile.at(x, y);
          // (Rows from the bottom up, as the plane's y: the painter's
          // world transform turns them.)
          image.setPixelColor(x, y, QColor(rgb[0], rgb[1], rgb[2], color.alpha()));
        }
      brush = QBrush(image);
      // One tile across a quarter of the section's smaller side, as on the
      // block (vtkLayerCakeSource's TileSize).
      const double tileSize = std::min(Frame.width, Frame.height) / 4.0;
      brush.setTransform(QTransform::fromScale(tileSize / tile.size, tileSize / tile.size));
    }
    catch (const std::exception&)
    {
      // (An unknown pattern: the document reader reported it; the colour.)
    }
    found = Patterns.emplace(key, brush).first;
  }
  return found->second;
}

QPainterPath SectionCanvas::below(int k) const
{
  // (Plane coordinates: the curve, then down past the section's bottom.)
  const Polyline2& curve = Model->boundaries[static_cast<std::size_t>(k)];
  QPainterPath path;
  if (curve.empty())
    return path;
  const double low = -Frame.height - 1.0;
  path.moveTo(curve.front().x(), curve.front().y());
  for (const Point2& p : curve)
    path.lineTo(p.x(), p.y());
  path.lineTo(curve.back().x(), low);
  path.lineTo(curve.front().x(), low);
  path.closeSubpath();
  return path;
}

void SectionCanvas::paintFront(QPainter& painter) const
{
  const QRectF section(0, 0, Frame.width, Frame.height);
  // The layers, each the region between its boundaries, in plane
  // coordinates (the view's transform), clipped to the section.
  const QPointF zero = View.toWidget(Point2(0, 0));
  const double s = 1.0 / View.unitsPerPixel();
  painter.save();
  painter.setTransform(QTransform(s, 0, 0, -s, zero.x(), zero.y()));
  painter.setClipRect(section);
  painter.setPen(Qt::NoPen);
  painter.fillRect(section, Qt::white);
  if (!Background.isNull())
  {
    const Box2& e = BackgroundExtent;
    // (The picture's top row at the extent's top.)
    painter.save();
    painter.translate(e.xmin, e.ymax);
    painter.scale(e.width() / Background.width(), -e.height() / Background.height());
    painter.drawImage(QPointF(0, 0), Background);
    painter.restore();
  }
  if (Model)
  {
    const int layers = Model->layerCount();
    QPainterPath under; // the region below the layer's lower boundary
    for (int k = 0; k < layers; ++k)
    {
      QPainterPath region;
      if (k + 1 < layers)
        region = below(Model->order[static_cast<std::size_t>(k)]);
      else
        region.addRect(section.adjusted(-1, -1, 1, 1));
      const QPainterPath layer = k == 0 ? region : region.subtracted(under);
      // (With a background to trace over, the layers let it show through.)
      painter.setOpacity(Background.isNull() ? 1.0 : 0.55);
      painter.fillPath(layer, layerBrush(k));
      if (k == SelectedLayer)
      {
        painter.setOpacity(1.0);
        painter.fillPath(layer, QBrush(QColor(40, 110, 220, 90), Qt::BDiagPattern));
        painter.fillPath(layer, QColor(40, 110, 220, 50));
      }
      under = region;
    }
    painter.setOpacity(1.0);
  }
  painter.restore();

  if (Model)
  {
    // The boundaries (the selected ones thick and blue), the faults in red,
    // the texture guides dashed; cut at the section's edge (a fold may lift
    // a boundary above the top, a fault's ends run on beyond it).
    painter.save();
    painter.setClipRect(QRectF(toWidget(Point2(0, Frame.height)), toWidget(Point2(Frame.width, 0))).normalized());
    for (std::size_t k = 0; k < Model->boundaries.size(); ++k)
    {
      const bool selected =
        std::find(SelectedBoundaries.begin(), SelectedBoundaries.end(), static_cast<int>(k)) != SelectedBoundaries.end();
      painter.setPen(QPen(selected ? QColor(30, 90, 220) : QColor(40, 40, 40), selected ? 3.5 : 1.5));
      painter.drawPolyline(widgetLine(Model->boundaries[k]));
    }
    painter.setPen(QPen(QColor(200, 20, 20), 2.5));
    for (const LayerCakeFault& f : Model->faults)
      for (const Polyline2& piece : f.pieces)
        painter.drawPolyline(widgetLine(piece));
    painter.restore();
  }
  if (Document && Model)
  {
    painter.setPen(QPen(QColor(120, 70, 20), 1.5, Qt::DashLine));
    for (const SectionStrokeOutcome& o : Model->strokes)
      if (o.accepted && o.op == SectionOp::Texture)
        for (const Polyline2& guide : Document->strokes[static_cast<std::size_t>(o.index)].guides)
          painter.drawPolyline(widgetLine(guide));
  }
}

void SectionCanvas::paintBlockFace(QPainter& painter) const
{
  // The top or the right side of the block: the layers where they meet it
  // (sampled along the face's edge on the section), in their colours.
  const Box2 box = faceBox();
  const QRectF rect(toWidget(fromPlane(Point2(box.xmin, box.ymax))), toWidget(fromPlane(Point2(box.xmax, box.ymin))));
  painter.fillRect(rect.normalized(), Qt::white);
  if (!Model)
    return;
  const bool top = Face == DrawView::Top;
  const int samples = 400;
  const double along = top ? Frame.width : Frame.height;
  int start = 0, layer = -2;
  auto fill = [&](int from, int to, int k)
  {
    if (k < 0)
      return;
    const double a = along * from / samples, b = along * to / samples;
    // Face coordinates: top (x, z), side (z, y).
    const QPointF p = top ? toWidget(Point2(a, 0)) : toWidget(Point2(0, a));
    const QPointF q = top ? toWidget(Point2(b, Frame.depth)) : toWidget(Point2(Frame.depth, b));
    painter.fillRect(QRectF(p, q).normalized(), layerColor(k));
  };
  for (int i = 0; i <= samples; ++i)
  {
    int k = -2;
    if (i < samples)
    {
      const double t = along * (i + 0.5) / samples;
      const Point2 onSection = top ? Point2(t, Frame.height * (1 - 1e-9)) : Point2(Frame.width * (1 - 1e-9), t);
      k = layerAt(*Model, onSection);
    }
    if (k != layer)
    {
      fill(start, i, layer);
      start = i;
      layer = k;
    }
  }
  painter.setPen(QPen(QColor(40, 40, 40), 1.5));
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(rect.normalized());
}

void SectionCanvas::paintEvent(QPaintEvent*)
{
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.fillRect(rect(), QColor(226, 226, 222));
  const DrawView face = CurrentPen == SectionPen::Draw ? Face : DrawView::Front;
  if (face == DrawView::Front)
    paintFront(painter);
  else
    paintBlockFace(painter);

  // The section's (or face's) edge.
  const Box2 box = faceBox();
  painter.setPen(QPen(QColor(20, 20, 20), 1.5));
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(QRectF(View.toWidget(Point2(box.xmin, box.ymax)), View.toWidget(Point2(box.xmax, box.ymin))));

  if (Document)
  {
    // The drawings of this face, and the strokes the rules rejected
    // (dashed; the one just rejected flashing).
    for (std::size_t i = 0; i < Document->strokes.size(); ++i)
    {
      const SectionStroke& s = Document->strokes[i];
      const DrawView strokeFace = s.op == SectionOp::Draw ? s.view : DrawView::Front;
      if (strokeFace != face)
        continue;
      bool rejected = false;
      if (Model && i < Model->strokes.size())
        rejected = !Model->strokes[i].accepted;
      if (s.op == SectionOp::Draw && !rejected)
      {
        QColor c(QString::fromStdString(s.color));
        painter.setPen(QPen(c.isValid() ? c : Qt::black, std::max(1.0, s.width), Qt::SolidLine, Qt::RoundCap));
        painter.drawPolyline(widgetLine(s.points));
        continue;
      }
      const bool flashing = static_cast<int>(i) == Flashing;
      if (!rejected && !flashing)
        continue;
      painter.setPen(QPen(flashing ? QColor(230, 0, 0) : QColor(150, 60, 60, 170), flashing ? 4 : 1.5, Qt::DashLine));
      if (s.op == SectionOp::Texture)
        for (const Polyline2& g : s.guides)
          painter.drawPolyline(widgetLine(g));
      else
        painter.drawPolyline(widgetLine(s.points));
      if (s.op == SectionOp::Fault)
        painter.drawLine(toWidget(s.forceFrom), toWidget(s.forceTo));
    }
  }
  // What is waiting: strokes drawn whose model is not shown yet, a fault
  // curve waiting for its force, a guide for its second.
  painter.setPen(QPen(QColor(30, 30, 120), 2));
  for (std::size_t i = 0; i < Waiting.size(); ++i)
    if (WaitingFace[i] == face)
      painter.drawPolyline(widgetLine(Waiting[i]));
  if (PendingFault && face == DrawView::Front)
  {
    painter.setPen(QPen(QColor(200, 20, 20), 2.5, Qt::DashLine));
    painter.drawPolyline(widgetLine(*PendingFault));
  }
  if (PendingGuide && face == DrawView::Front)
  {
    painter.setPen(QPen(QColor(120, 70, 20), 2, Qt::DashLine));
    painter.drawPolyline(widgetLine(*PendingGuide));
  }
  if (Drawing && !Current.empty())
  {
    QColor c = CurrentPen == SectionPen::Fault ? QColor(200, 20, 20)
      : CurrentPen == SectionPen::Draw         ? QColor(QString::fromStdString(DrawColor))
      : CurrentPen == SectionPen::Texture      ? QColor(120, 70, 20)
                                               : QColor(20, 20, 20);
    painter.setPen(QPen(c.isValid() ? c : Qt::black, CurrentPen == SectionPen::Draw ? std::max(1.0, DrawWidth) : 2.0,
      Qt::SolidLine, Qt::RoundCap));
    painter.drawPolyline(widgetLine(Current));
  }
  // The face's name.
  painter.setPen(QColor(60, 60, 60));
  const QString name = face == DrawView::Top ? tr("Top of the block (x along the section, z toward you)")
    : face == DrawView::Side                 ? tr("Right side of the block (z, y), seen from the right")
                                             : tr("The section");
  painter.drawText(QPointF(8, 16), name);
}

// --- Pen -------------------------------------------------------------------

int SectionCanvas::nearestBoundary(const Polyline2& points) const
{
  if (!Model || points.empty())
    return -1;
  int best = -1;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < Model->boundaries.size(); ++k)
  {
    double sum = 0.0;
    for (const Point2& p : points)
      sum += distanceToPolyline(Model->boundaries[k], p);
    if (sum < bestDistance)
      bestDistance = sum, best = static_cast<int>(k);
  }
  return best;
}

void SectionCanvas::click(const QPointF& at, Qt::KeyboardModifiers modifiers)
{
  if (!Model)
    return;
  // The boundary nearest the click within the pick distance, else the layer.
  int boundary = -1;
  double nearest = PickDistance;
  for (std::size_t k = 0; k < Model->boundaries.size(); ++k)
  {
    const double d = distanceToLine(widgetLine(Model->boundaries[k]), at);
    if (d <= nearest)
      nearest = d, boundary = static_cast<int>(k);
  }
  if (boundary >= 0)
  {
    SelectedLayer = -1;
    auto found = std::find(SelectedBoundaries.begin(), SelectedBoundaries.end(), boundary);
    if (modifiers & Qt::ShiftModifier)
    {
      if (found == SelectedBoundaries.end())
        SelectedBoundaries.push_back(boundary);
      else
        SelectedBoundaries.erase(found);
    }
    else
      SelectedBoundaries = { boundary };
  }
  else
  {
    SelectedBoundaries.clear();
    SelectedLayer = layerAt(*Model, toFace(at)); // (-1 outside the section)
  }
  update();
  Q_EMIT stateChanged();
}

void SectionCanvas::emitStroke(SectionStroke stroke)
{
  if (stroke.op == SectionOp::Texture)
    for (const Polyline2& g : stroke.guides)
      Waiting.push_back(g), WaitingFace.push_back(DrawView::Front);
  else
  {
    Waiting.push_back(stroke.points);
    WaitingFace.push_back(stroke.op == SectionOp::Draw ? stroke.view : DrawView::Front);
  }
  update();
  Q_EMIT strokeDrawn(stroke);
}

void SectionCanvas::penLifted(const Polyline2& points)
{
  SectionStroke s;
  s.points = points;
  switch (CurrentPen)
  {
    case SectionPen::Select:
      return;
    case SectionPen::Boundary:
      s.op = SectionOp::Boundary;
      break;
    case SectionPen::Redraw:
      s.op = SectionOp::Redraw;
      // (No boundary at all: boundary 0, which the rules reject by name.)
      s.boundary = SelectedBoundaries.size() == 1 ? SelectedBoundaries.front() : std::max(0, nearestBoundary(points));
      break;
    case SectionPen::Fold:
      s.op = SectionOp::Fold;
      s.allBoundaries = SelectedBoundaries.empty();
      s.boundaries = SelectedBoundaries;
      break;
    case SectionPen::Fault:
      if (!PendingFault)
      {
        PendingFault = points;
        update();
        Q_EMIT stateChanged();
        return;
      }
      s.op = SectionOp::Fault;
      s.points = *PendingFault;
      s.forceFrom = points.front();
      s.forceTo = points.back();
      PendingFault.reset();
      Q_EMIT stateChanged();
      break;
    case SectionPen::Texture:
      if (!PendingGuide)
      {
        PendingGuide = points;
        PendingGuideLayer = SelectedLayer;
        if (PendingGuideLayer < 0 && Model)
          PendingGuideLayer = std::max(0, layerAt(*Model, points[points.size() / 2]));
        update();
        Q_EMIT stateChanged();
        return;
      }
      s.op = SectionOp::Texture;
      s.points.clear();
      s.layer = std::max(0, PendingGuideLayer);
      s.guides = { *PendingGuide, points };
      PendingGuide.reset();
      Q_EMIT stateChanged();
      break;
    case SectionPen::Draw:
      s.op = SectionOp::Draw;
      s.view = Face;
      s.color = DrawColor;
      s.width = DrawWidth;
      break;
  }
  emitStroke(std::move(s));
}

void SectionCanvas::finishTexture()
{
  if (!PendingGuide)
    return;
  SectionStroke s;
  s.op = SectionOp::Texture;
  s.layer = std::max(0, PendingGuideLayer);
  s.guides = { *PendingGuide };
  PendingGuide.reset();
  Q_EMIT stateChanged();
  emitStroke(std::move(s));
}

void SectionCanvas::mousePressEvent(QMouseEvent* event)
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
  PressedAt = event->localPos();
  Current = { toFace(event->localPos()) };
}

void SectionCanvas::mouseMoveEvent(QMouseEvent* event)
{
  if (Panning)
  {
    View.pan(event->localPos() - PanFrom);
    PanFrom = event->localPos();
    update();
    return;
  }
  if (!Drawing)
    return;
  const Point2 p = toFace(event->localPos());
  if (Current.empty() || p != Current.back())
    Current.push_back(p);
  update();
}

void SectionCanvas::mouseReleaseEvent(QMouseEvent* event)
{
  if (event->button() == Qt::MiddleButton)
  {
    Panning = false;
    return;
  }
  if (event->button() != Qt::LeftButton || !Drawing)
    return;
  Drawing = false;
  const Point2 p = toFace(event->localPos());
  if (Current.empty() || p != Current.back())
    Current.push_back(p);
  const QPointF moved = event->localPos() - PressedAt;
  const bool isClick = Current.size() < 2 || (std::hypot(moved.x(), moved.y()) < 3.0 && Current.size() <= 3);
  update();
  if (CurrentPen == SectionPen::Select)
  {
    if (isClick)
      click(event->localPos(), event->modifiers());
    return;
  }
  if (Current.size() >= 2)
    penLifted(Current);
}

void SectionCanvas::wheelEvent(QWheelEvent* event)
{
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0)
    return;
  View.zoom(event->position(), steps);
  update();
}

void SectionCanvas::keyPressEvent(QKeyEvent* event)
{
  if (event->key() == Qt::Key_Escape)
  {
    if (Drawing)
      Drawing = false;
    else if (PendingFault || PendingGuide)
    {
      PendingFault.reset();
      PendingGuide.reset();
      Q_EMIT stateChanged();
    }
    else
      clearSelection();
    update();
    return;
  }
  if (event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter)
  {
    finishTexture();
    return;
  }
  QWidget::keyPressEvent(event);
}

void SectionCanvas::resizeEvent(QResizeEvent* event)
{
  View.resized(event->oldSize().isValid() ? event->oldSize() : size(), size(), faceBox());
}

// --- Where to click --------------------------------------------------------

std::optional<QPointF> SectionCanvas::boundaryPoint(int k) const
{
  if (!Model || k < 0 || k >= static_cast<int>(Model->boundaries.size()) || CurrentPen == SectionPen::Draw)
    return std::nullopt;
  // The point of the curve farthest from the other boundaries (so that a
  // click there picks this one), away from the section's edges.
  std::optional<QPointF> best;
  double bestDistance = -1.0;
  const Polyline2& curve = Model->boundaries[static_cast<std::size_t>(k)];
  std::vector<QPolygonF> others;
  for (std::size_t j = 0; j < Model->boundaries.size(); ++j)
    if (static_cast<int>(j) != k)
      others.push_back(widgetLine(Model->boundaries[j]));
  for (std::size_t i = 0; i + 1 < curve.size(); ++i)
  {
    const Point2 p = 0.5 * (curve[i] + curve[i + 1]);
    if (p.x() < 0.02 * Frame.width || p.x() > 0.98 * Frame.width || p.y() <= 0 || p.y() >= Frame.height)
      continue;
    const QPointF w = toWidget(p);
    if (!rect().contains(w.toPoint()))
      continue;
    double d = std::numeric_limits<double>::infinity();
    for (const QPolygonF& o : others)
      d = std::min(d, distanceToLine(o, w));
    if (d > bestDistance)
      bestDistance = d, best = w;
  }
  return best;
}

std::optional<QPointF> SectionCanvas::layerPoint(int k) const
{
  if (!Model || k < 0 || k >= Model->layerCount() || CurrentPen == SectionPen::Draw)
    return std::nullopt;
  // The sample inside the layer farthest from every boundary and fault.
  std::vector<QPolygonF> lines;
  for (const Polyline2& b : Model->boundaries)
    lines.push_back(widgetLine(b));
  for (const LayerCakeFault& f : Model->faults)
    for (const Polyline2& piece : f.pieces)
      lines.push_back(widgetLine(piece));
  std::optional<QPointF> best;
  double bestDistance = PickDistance;
  const int nx = 60, ny = 40;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
    {
      const Point2 p(Frame.width * (i + 0.5) / nx, Frame.height * (j + 0.5) / ny);
      if (layerAt(*Model, p) != k)
        continue;
      const QPointF w = toWidget(p);
      if (!rect().contains(w.toPoint()))
        continue;
      double d = std::numeric_limits<double>::infinity();
      for (const QPolygonF& line : lines)
        d = std::min(d, distanceToLine(line, w));
      if (d > bestDistance)
        bestDistance = d, best = w;
    }
  return best;
}
}
