// The main window of GeoSketch Studio (map mode): the canvas, the series
// tree and the 3D view of the coarse model, which follows the pen: each
// stroke goes to the session worker as it ends, and the tree and the view
// are updated when the worker has the new model, while the canvas goes on
// taking strokes.
#pragma once

#include "MapDocument.h"
#include "SessionWorker.h"
#include "SketchWindow.h"

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <QSet>

#include <array>
#include <optional>
#include <string>

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QVTKOpenGLNativeWidget;
class vtkCallbackCommand;
class vtkCutBlockScene;
class vtkGenericOpenGLRenderWindow;
class vtkImplicitPlaneRepresentation;
class vtkImplicitPlaneWidget2;
class vtkMultiBlockDataSet;
class vtkRenderer;

namespace geosketch::studio
{
class MapCanvas;
class SeriesTree;

class StudioWindow : public SketchWindow
{
  Q_OBJECT
public:
  /// A window on `document` (its strokes shown and modelled), saved to
  /// `path` by Save (empty: Save asks).
  StudioWindow(MapDocument document, std::string path, std::array<int, 3> resolution = { 50, 50, 18 });
  ///@{
  /// What a user picks in the toolbar: the pen, the rock of the next
  /// contact (none: a new rock), its side.
  void choosePen(Pen pen);
  void chooseRock(const std::optional<std::string>& rock);
  void chooseSide(Side side);
  /// The look of the rock chosen in the palette (an existing rock), as its
  /// colour button and pattern box set it: a change of the legend.
  void chooseRockLook(const std::optional<std::string>& color, const std::optional<std::string>& pattern);
  ///@}
  /// Types the dip of recognized symbol `symbol` (an index into the
  /// interpretation's symbols): its strokes give way to the structure read,
  /// with that dip (as double-clicking its symbol on the canvas asks).
  void correctDip(int symbol, double dip);
  /// Opens the map document at `path` in this window (its autosaved sketch
  /// when there is one, Autosave.h): the sketch before is left as saved.
  /// Throws DocumentError for a document that cannot be used.
  void openDocument(const std::string& path) override;

  MapCanvas* canvas() const { return Canvas; }
  SeriesTree* seriesTree() const { return Tree; }
  /// The rock palette (its text: the rock the next contact closes).
  QComboBox* rockPalette() const { return Rock; }
  /// Which side of the next contact gets the rock (0 the smaller, 1 left, 2 right).
  QComboBox* sidePicker() const { return SidePicker; }
  /// The sketch as the last model made shows it (null before the first).
  const SketchState& state() const { return State; }
  /// Writes the document (a temporary file renamed; throws on failure).
  void saveTo(const std::string& path) const override;
  /// Writes the model's solids as `geosketch build` writes them (.vtm, .ts
  /// or .obj, by the extension), or as glTF (.gltf, ModelGltf.h); the whole
  /// block, or the block cut along the line when the 3D view shows that.
  /// Throws on failure (DocumentError for another extension).
  void exportModel(const std::string& path) const override;
  /// The least corner of what the 3D view shows (the rocks as drawn:
  /// exploded, exaggerated, cut).
  std::array<double, 3> viewLow() const;
  /// The rocks the 3D view shows (by name, in block order).
  const QStringList& rocksInView() const { return InView; }

private Q_SLOTS:
  void strokeDrawn(const geosketch::Stroke& stroke);
  void sketchUpdated(const geosketch::studio::SketchState& state);
  void undo();
  void redo();
  /// The model meshed at the high resolution, on demand (until the next change).
  void refine();

private:
  bool hasSketch() const override { return State.document != nullptr; }
  Box2 sketchBox() const override;
  void showBackground(const QImage& image, const Box2& extent) override;
  void buildActions();
  /// The rock chosen in the palette, with its legend entry (none: a new rock).
  std::optional<RockLegend> paletteRock() const;
  void showPaletteRock();
  void showModel();

  MapCanvas* Canvas = nullptr;
  SeriesTree* Tree = nullptr;
  QAction* CutAction = nullptr;
  QAction* PlaneAction = nullptr;
  vtkSmartPointer<vtkCutBlockScene> CutScene; // (when the block goes through filters)
  vtkSmartPointer<vtkImplicitPlaneRepresentation> Plane;
  vtkSmartPointer<vtkImplicitPlaneWidget2> PlaneWidget;
  vtkSmartPointer<vtkCallbackCommand> OnPlane;
  std::array<double, 3> PlaneOrigin{}, PlaneNormal{};
  bool PlaneSet = false;
  vtkSmartPointer<vtkMultiBlockDataSet> Shown3D;
  std::vector<std::pair<Pen, QAction*>> PenActions;
  QComboBox* Rock = nullptr;
  QComboBox* SidePicker = nullptr;
  QPushButton* RockColor = nullptr;
  QComboBox* RockPattern = nullptr;
  QSlider* Explode = nullptr;
  QDoubleSpinBox* ZScale = nullptr;
  bool CameraPlaced = false;

  SessionWorker* Worker = nullptr;
  SketchState State;
  QSet<QString> Hidden; // rocks unticked in the tree
  QStringList InView;
  std::vector<Stroke> Shown; // on the canvas: the document's and those drawn since
  std::vector<bool> ShownAccepted;
};
}
