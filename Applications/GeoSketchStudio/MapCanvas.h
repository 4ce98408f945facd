// The map canvas of GeoSketch Studio: the map's boundary and its strokes in
// map coordinates (y up), drawn with the pen chosen. A stroke is the
// positions of one press-move-release of the left button (or of a pen
// tablet's tip, taken as the mouse: pressure and tilt are ignored), with
// the times of its events (seconds from the first stroke) and the zoom it was drawn at (map units
// per pixel, map-sketch.md), handed on as it ends; Esc while drawing
// cancels it. The wheel zooms about the cursor, a middle-button drag pans.
#pragma once

#include "CanvasView.h"
#include "MapDocument.h"

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QWidget>

class QPainter;

#include <optional>
#include <string>
#include <vector>

namespace geosketch::studio
{
class MapCanvas : public QWidget
{
  Q_OBJECT
public:
  explicit MapCanvas(QWidget* parent = nullptr);

  /// The map shown (its bounds; the view fitted to them).
  void setMap(const MapFrame& map);
  /// The strokes shown, with whether each contact was accepted (a
  /// rejected one is drawn dashed).
  void setStrokes(const std::vector<Stroke>& strokes, const std::vector<bool>& accepted);
  /// The structures read from the sketch (recognized symbols and typed
  /// structures), drawn as their clean map symbols with their dips; the
  /// strokes a symbol was read from (`drawnFrom`) are drawn faint beneath.
  void setStructures(const std::vector<Structure>& structures, const std::vector<int>& drawnFrom,
    const std::vector<bool>& dipMissing = {});
  /// The structure drawn nearest to a widget point, within 20 pixels of
  /// its symbol (-1: none).
  int structureAt(const QPointF& at) const;
  /// A picture to trace over (a scanned map, a photograph of an outcrop),
  /// drawn under the strokes over `extent` (map coordinates); a null image
  /// removes it.
  void setBackground(const QImage& image, const Box2& extent);
  /// Flashes stroke `index` (a rejected contact) for a moment.
  void flash(int index);

  ///@{
  /// What the next stroke is drawn with: the pen, and for contacts the
  /// rock it closes (none: a new rock is named) and its side.
  void setPen(Pen pen);
  Pen pen() const { return CurrentPen; }
  void setRock(std::optional<std::string> rock) { CurrentRock = std::move(rock); }
  void setSide(Side side) { CurrentSide = side; }
  /// The symbol group of the next strokes (none: grouped by pen and time).
  void setGroup(std::optional<long long> group) { CurrentGroup = group; }
  ///@}

  /// Where a map point is on the widget, and back.
  QPointF toWidget(const Point2& p) const;
  Point2 toMap(const QPointF& w) const;
  /// Map units per pixel in the current view.
  double mapUnitsPerPixel() const { return View.unitsPerPixel(); }
  /// Refits the view to the map.
  void fit();
  /// Shows the map at this many map units per pixel, `centre` in the middle.
  void setView(double mapUnitsPerPixel, const Point2& centre);

Q_SIGNALS:
  void strokeDrawn(const geosketch::Stroke& stroke);
  /// A structure's symbol double-clicked (its index in setStructures').
  void structureActivated(int index);

protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

private:
  static QColor penColor(Pen pen);
  void drawStructure(QPainter& painter, const Structure& s, bool dipMissing) const;
  void addPoint(const QPointF& at, unsigned long timestamp);

  MapFrame Map;
  CanvasView View;
  std::vector<Stroke> Strokes;
  std::vector<bool> Accepted;
  QImage Background;
  Box2 BackgroundExtent;
  std::vector<Structure> Structures;
  std::vector<bool> DipMissing;
  std::vector<bool> Faint; // per stroke: a symbol's, drawn faint
  int Flashing = -1;

  Pen CurrentPen = Pen::Contact;
  std::optional<std::string> CurrentRock;
  Side CurrentSide = Side::Unspecified;
  std::optional<long long> CurrentGroup;

  bool Drawing = false;
  Stroke Current;
  unsigned long FirstTimestamp = 0;
  bool Started = false;
  bool Panning = false;
  QPointF PanFrom;
};
}
