// The main window of GeoSketch Studio in section mode (the layer-cake
// illustrator): the section canvas, the layer table and the 3D view of the
// textured block, which follows the pen: each operation goes to the section
// worker as the pen lifts, and the table and the view are updated when the
// worker has the new block, while the canvas goes on taking strokes.
#pragma once

#include "SectionCanvas.h"
#include "SectionWorker.h"
#include "SketchWindow.h"

#include "vtkSmartPointer.h"

#include <QStringList>

#include <optional>
#include <string>
#include <utility>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QVTKOpenGLNativeWidget;
class vtkGenericOpenGLRenderWindow;
class vtkRenderer;

namespace geosketch::studio
{
class LayerTable;

class SectionWindow : public SketchWindow
{
  Q_OBJECT
public:
  /// A window on `document` (its strokes applied), saved to `path` by Save
  /// (empty: Save asks).
  SectionWindow(SectionDocument document, std::string path);
  ///@{
  /// What a user picks in the toolbar: the pen, the face the Draw pen draws
  /// on, its colour ("#rrggbb") and width.
  void choosePen(SectionPen pen);
  void chooseFace(DrawView face);
  void chooseDrawColor(const std::string& color);
  void chooseDrawWidth(double width);
  ///@}
  /// Opens the section document at `path` in this window (its autosaved
  /// sketch when there is one). Throws DocumentError for one that cannot be used.
  void openDocument(const std::string& path) override;

  SectionCanvas* canvas() const { return Canvas; }
  LayerTable* layerTable() const { return Layers; }
  /// The sketch as the last block made shows it (null document before the first).
  const SectionState& state() const { return State; }
  /// Writes the document (a temporary file renamed; throws on failure).
  void saveTo(const std::string& path) const override;
  /// Writes the block as `geosketch section -o` writes it (.vtm, .gltf or
  /// .obj with its .mtl and pattern images), or as GOCAD TSurf (.ts, a
  /// TSURF per layer block in its colour). Throws on failure (DocumentError
  /// for another extension).
  void exportModel(const std::string& path) const override;
  /// The layer blocks the 3D view shows (by name, in block order).
  const QStringList& blocksInView() const { return InView; }

private Q_SLOTS:
  void strokeDrawn(const geosketch::SectionStroke& stroke);
  void sketchUpdated(const geosketch::studio::SectionState& state);

private:
  bool hasSketch() const override { return State.document != nullptr; }
  Box2 sketchBox() const override;
  void showBackground(const QImage& image, const Box2& extent) override;
  void buildActions();
  void showModel();

  SectionCanvas* Canvas = nullptr;
  LayerTable* Layers = nullptr;
  std::vector<std::pair<SectionPen, QAction*>> PenActions;
  QComboBox* FacePicker = nullptr;
  QPushButton* ColorButton = nullptr;
  QDoubleSpinBox* WidthBox = nullptr;
  QComboBox* ViewPicker = nullptr;
  QAction* OutlinesAction = nullptr;
  bool CameraPlaced = false;
  int ShownView = -1;

  SectionWorker* Worker = nullptr;
  SectionState State;
  QStringList InView;
};
}
