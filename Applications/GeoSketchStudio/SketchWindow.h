// What the two main windows of GeoSketch Studio (a map's, StudioWindow,
// and a section's, SectionWindow) have in common: the 3D view (a
// QVTKOpenGLNativeWidget, dragged to rotate), the status bar, the worker
// thread that holds the sketch's session, the queue of changes asked of it
// and not answered yet (with when each was asked: the pen-to-model times),
// the document's file and its autosave, Open (a document of the other kind
// in a window of its own), Save, Export, Screenshot and the picture to trace
// over.
// The window of each kind makes its canvas, its worker and its model.
#pragma once

#include "Geometry2.h"

#include "vtkSmartPointer.h"

#include <QImage>
#include <QMainWindow>
#include <QThread>

#include <deque>
#include <optional>
#include <string>
#include <vector>

class QLabel;
class QVTKOpenGLNativeWidget;
class vtkGenericOpenGLRenderWindow;
class vtkRenderer;

namespace geosketch::studio
{
class SketchWindow : public QMainWindow
{
  Q_OBJECT
public:
  /// Stops the worker (a change under way is finished first).
  ~SketchWindow() override;

  /// Autosaves after every change as the sketch of the document at
  /// `documentPath` (Autosave.h; empty: a new sketch); off until set.
  void setAutosave(std::string documentPath) { AutosaveKey = std::move(documentPath); }
  /// Says `message` in the status bar.
  void say(const QString& message);
  /// Opens the document at `path` in this window (its autosaved sketch when
  /// there is one, Autosave.h): the sketch before is left as saved. Throws
  /// DocumentError for a document that cannot be used.
  virtual void openDocument(const std::string& path) = 0;
  /// Shows the picture at `path` under the sketch over `extent` (the
  /// sketch's plane: map or section coordinates); an empty path removes it.
  /// False when it cannot be read.
  bool setBackground(const std::string& path, const Box2& extent);
  /// Whether every change asked has its model.
  bool upToDate() const { return Requested.empty() && hasSketch(); }
  /// Writes the document (a temporary file renamed; throws on failure).
  virtual void saveTo(const std::string& path) const = 0;
  /// Writes the model to `path` by its extension (throws on failure).
  virtual void exportModel(const std::string& path) const = 0;
  /// The screenshot as a PNG file (a temporary name renamed); false when
  /// it cannot be written.
  bool saveScreenshot(const std::string& path);
  /// The window as it is shown, the 3D view rendered first.
  QImage screenshot();
  /// The per-change times (ms, pen lifted to model shown), in order.
  const std::vector<double>& penToModelTimes() const { return PenToModel; }

Q_SIGNALS:
  /// Every change asked so far has its model.
  void modelUpToDate();

protected:
  /// A window on the document at `path` (empty: Save asks), of the files
  /// `documents` names (a file dialog filter), exporting to `exports`;
  /// `section`: its autosave is a section's.
  SketchWindow(std::string path, QString documents, QString exports, bool section);
  /// Whether a first state of the sketch has come.
  virtual bool hasSketch() const = 0;
  /// The sketch's extent on its plane (a map's bounds, a section's frame).
  virtual Box2 sketchBox() const = 0;
  /// Puts `image` under the canvas over `extent` (a null image: none).
  virtual void showBackground(const QImage& image, const Box2& extent) = 0;
  /// Runs `worker` on the worker thread (its `failed(QString)` said in the
  /// status bar); the window's changes go to its slots through request().
  void startWorker(QObject* worker);
  /// Asks the worker for `method` (a change, or the state): answered by a
  /// state, or by `failed`, in order.
  void request(const char* method, QGenericArgument first = QGenericArgument(), QGenericArgument second = QGenericArgument());
  /// The answer to the oldest change asked has come: when it was asked.
  qint64 answered();
  /// Shown: the time from `asked` is one of the pen-to-model times (not
  /// for the first state, which nobody drew), and when nothing more is
  /// asked the model is up to date.
  void modelShown(qint64 asked, bool first);
  /// The document saved as `Path` and its autosave removed.
  void save();
  void exportAs();
  void exportScreenshot();
  /// Asks for a document: of this window's kind, opened here; of the other,
  /// in a window of its own.
  void open();
  /// Asks for a picture to trace over and its extent.
  void chooseBackground();

  QVTKOpenGLNativeWidget* View = nullptr;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> RenderWindow;
  vtkSmartPointer<vtkRenderer> Renderer;
  QLabel* Status = nullptr;
  std::string Path;
  std::optional<std::string> AutosaveKey;
  /// Each change asked of the worker and not answered yet: when it was
  /// asked (ms since the epoch; the pen lifted, for a stroke).
  std::deque<qint64> Requested;

private Q_SLOTS:
  void changeFailed(const QString& message);

private:
  QString Documents, Exports;
  bool Section = false;
  QThread WorkerThread;
  QObject* Worker = nullptr;
  std::vector<double> PenToModel;
};
}
