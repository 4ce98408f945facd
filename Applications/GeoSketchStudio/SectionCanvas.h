// The section canvas of GeoSketch Studio: the vertical section (x along it,
// y up) with its layers filled in their colours and patterns, their
// boundaries, the faults in red, the texture guides and the drawings; and
// the pens of section-sketch.md's operations. A stroke is the positions of
// one press-move-release of the left button (a pen tablet's tip is taken as
// the mouse: pressure and tilt are ignored), handed on as an operation when
// the pen lifts:
//
// - Select: a click picks the boundary within 8 pixels (Shift adds or
//   removes one), else the layer under it; outside the section it clears.
// - Boundary: a new boundary.
// - Redraw: replaces the selected boundary (none or several selected: the
//   one nearest the stroke).
// - Fold: folds the selected boundaries (none selected: all).
// - Fault: the fault curve, then a second stroke for the force vector
//   (from where it starts to where it ends: toward the fault is reverse,
//   away is normal).
// - Texture: a guide for the selected layer (none selected: the layer
//   under the guide's middle); a second guide applies both (compression),
//   Enter (or another pen) applies the one.
// - Draw: a drawing in the face shown (front, top or side of the block:
//   setFace), in the colour and width chosen, projected onto the block.
//
// Esc cancels the stroke being drawn, else the fault curve or guide
// waiting for its second stroke, else the selection. The wheel zooms about
// the cursor, a middle-button drag pans.
#pragma once

#include "CanvasView.h"
#include "LayerCakeModel.h"

#include <QColor>
#include <QImage>
#include <QWidget>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class QPainter;
class QPainterPath;

namespace geosketch::studio
{
enum class SectionPen
{
  Select,
  Boundary,
  Redraw,
  Fold,
  Fault,
  Texture,
  Draw
};

class SectionCanvas : public QWidget
{
  Q_OBJECT
public:
  explicit SectionCanvas(QWidget* parent = nullptr);

  /// The section shown (the view fitted to it).
  void setSection(const SectionFrame& frame);
  /// The sketch shown: the document (its layers' looks, texture guides,
  /// drawings and the strokes the rules rejected, drawn dashed) and its
  /// model. The strokes drawn since the last call are shown as drawn until
  /// a call with `upToDate`.
  void setSketch(std::shared_ptr<const SectionDocument> document, std::shared_ptr<const LayerCakeModel> model,
    bool upToDate);
  /// A picture to trace over (a photograph of an outcrop, a scanned
  /// section), drawn under the front face over `extent` (section
  /// coordinates); a null image removes it.
  void setBackground(const QImage& image, const Box2& extent);
  /// Flashes stroke `index` (a rejected one) for a moment.
  void flash(int index);

  ///@{
  /// What the next stroke is drawn with. A guide waiting for its second
  /// is applied with one when the pen changes; a fault curve waiting for
  /// its force is dropped.
  void setPen(SectionPen pen);
  SectionPen pen() const { return CurrentPen; }
  /// The face the Draw pen draws on (and the canvas shows while it is
  /// chosen): `top` (x, z; the front edge z = depth at the bottom), `front`
  /// (the section) or `side` (z, y; the face x = width, seen from the right).
  void setFace(DrawView face);
  DrawView face() const { return Face; }
  void setDrawColor(const std::string& color) { DrawColor = color; }
  void setDrawWidth(double width) { DrawWidth = width; }
  ///@}

  ///@{
  /// The selection: boundaries (indices into the model's) and a layer (-1: none).
  const std::vector<int>& selectedBoundaries() const { return SelectedBoundaries; }
  int selectedLayer() const { return SelectedLayer; }
  void clearSelection();
  ///@}
  /// Applies the guide waiting for its second with one guide (as Enter does).
  void finishTexture();
  /// What the pen waits for, for the status bar (empty: nothing).
  QString waitingFor() const;

  /// Where a point of the face shown is on the widget, and back (face
  /// coordinates as the document keeps them for that face).
  QPointF toWidget(const Point2& p) const;
  Point2 toFace(const QPointF& w) const;
  /// A widget point that a click of the Select pen takes for boundary `k`
  /// (front face), or for a point inside layer `k`; none when there is no such
  /// boundary or layer on screen.
  std::optional<QPointF> boundaryPoint(int k) const;
  std::optional<QPointF> layerPoint(int k) const;
  /// Refits the view to the face shown.
  void fit();

Q_SIGNALS:
  void strokeDrawn(const geosketch::SectionStroke& stroke);
  /// The selection or what the pen waits for changed.
  void stateChanged();

protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

private:
  /// The face's box in the plane the view shows (y up).
  Box2 faceBox() const;
  /// A face point in that plane, and back.
  Point2 toPlane(const Point2& p) const;
  Point2 fromPlane(const Point2& p) const;
  QPolygonF widgetLine(const Polyline2& points) const;
  QColor layerColor(int layer) const;
  QBrush layerBrush(int layer) const;
  void paintFront(QPainter& painter) const;
  void paintBlockFace(QPainter& painter) const;
  /// The region below boundary curve `k` within the section (widget coordinates).
  QPainterPath below(int k) const;
  void click(const QPointF& at, Qt::KeyboardModifiers modifiers);
  void penLifted(const Polyline2& points);
  void emitStroke(SectionStroke stroke);
  /// The boundary whose curve runs nearest the points (-1: none).
  int nearestBoundary(const Polyline2& points) const;

  SectionFrame Frame;
  CanvasView View;
  DrawView Face = DrawView::Front;
  std::shared_ptr<const SectionDocument> Document;
  std::shared_ptr<const LayerCakeModel> Model;
  std::vector<Polyline2> Waiting; // drawn, their model not shown yet (face coordinates, with their face)
  std::vector<DrawView> WaitingFace;
  mutable std::map<std::string, QBrush> Patterns; // pattern tiles by pattern and colour
  QImage Background;
  Box2 BackgroundExtent;
  int Flashing = -1;

  SectionPen CurrentPen = SectionPen::Boundary;
  std::string DrawColor = "#1f5fd1";
  double DrawWidth = 3.0;
  std::vector<int> SelectedBoundaries;
  int SelectedLayer = -1;
  std::optional<Polyline2> PendingFault;
  std::optional<Polyline2> PendingGuide;
  int PendingGuideLayer = -1;

  bool Drawing = false;
  Polyline2 Current;
  QPointF PressedAt;
  bool Panning = false;
  QPointF PanFrom;
};
}

Q_DECLARE_METATYPE(geosketch::SectionStroke)
