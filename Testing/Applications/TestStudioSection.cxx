// GeoSketch Studio's section mode driven as a user drives it, with Qt
// Test's mouse and keyboard events under the X display the suite runs with
// (Xvfb in CI): a section sketched boundary by boundary, two of them picked
// and folded, a reverse fault drawn with its force, a rejected boundary, a
// guided texture, a drawing on the block's top and a layer's look changed
// in the layer table, the model and the block checked after each; undo and
// redo with Ctrl+Z and Ctrl+Shift+Z; Esc dropping a fault that waits for its
// force; saving and opening again.
#include "LayerTable.h"
#include "SectionCanvas.h"
#include "SectionWindow.h"

#include "SectionCurves.h"
#include "SectionDocument.h"

#include "ResidentMemory.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPolyData.h"

#include <QSurfaceFormat>
#include <QtTest/QtTest>

#include <filesystem>
#include <fstream>
#include <memory>

using namespace geosketch;
using namespace geosketch::studio;

class TestStudioSection : public QObject
{
  Q_OBJECT

private:
  std::unique_ptr<SectionWindow> Window;

  SectionCanvas* canvas() const { return Window->canvas(); }

  /// Draws `points` with the mouse: press at the first, a move to each
  /// next one, release at the last (sub-pixel positions, as a tablet gives).
  void draw(const Polyline2& points, Qt::KeyboardModifiers modifiers = Qt::NoModifier)
  {
    SectionCanvas* c = canvas();
    auto send = [&](QEvent::Type type, const Point2& p, Qt::MouseButton button, Qt::MouseButtons buttons)
    {
      QMouseEvent event(type, c->toWidget(p), button, buttons, modifiers);
      QApplication::sendEvent(c, &event);
    };
    send(QEvent::MouseButtonPress, points.front(), Qt::LeftButton, Qt::LeftButton);
    for (std::size_t i = 1; i < points.size(); ++i)
      send(QEvent::MouseMove, points[i], Qt::NoButton, Qt::LeftButton);
    send(QEvent::MouseButtonRelease, points.back(), Qt::LeftButton, Qt::NoButton);
  }

  /// A click of the Select pen at a section point.
  void click(const Point2& p, Qt::KeyboardModifiers modifiers = Qt::NoModifier)
  {
    QTest::mouseClick(canvas(), Qt::LeftButton, modifiers, canvas()->toWidget(p).toPoint());
  }

  /// A wavy line across the section at height y.
  static Polyline2 across(double y, double wave = 8)
  {
    Polyline2 line;
    for (int i = 0; i <= 20; ++i)
      line.emplace_back(50.0 * i, y + wave * std::sin(i * 0.7));
    return line;
  }

  bool waitForModel() { return QTest::qWaitFor([this] { return Window->upToDate(); }, 20000); }
  const SectionDocument& document() const { return *Window->state().document; }
  const LayerCakeModel& model() const { return *Window->state().model; }

  /// The blocks of the 3D view's model (vtkLayerCakeSource's "layers").
  vtkMultiBlockDataSet* layers() const
  {
    return vtkMultiBlockDataSet::SafeDownCast(Window->state().block->GetBlock(0));
  }

  /// The field value of the first block of layer `layer`.
  double layerField(int layer, const char* name, int component) const
  {
    vtkMultiBlockDataSet* l = layers();
    for (unsigned int b = 0; b < l->GetNumberOfBlocks(); ++b)
    {
      auto* poly = vtkPolyData::SafeDownCast(l->GetBlock(b));
      if (poly && poly->GetFieldData()->GetArray("Layer")->GetTuple1(0) == layer)
        return poly->GetFieldData()->GetArray(name)->GetComponent(0, component);
    }
    return -1;
  }

  void sketchThreeBoundaries()
  {
    Window->choosePen(SectionPen::Boundary);
    for (double y : { 100.0, 200.0, 300.0 })
    {
      draw(across(y));
      QVERIFY(waitForModel());
      QVERIFY(Window->state().change.accepted);
    }
  }

private Q_SLOTS:
  void init()
  {
    SectionDocument empty;
    empty.section = SectionFrame{ 1000, 400, 600 };
    Window = std::make_unique<SectionWindow>(empty, std::string());
    Window->show();
    QVERIFY(QTest::qWaitForWindowExposed(Window.get()));
    QApplication::setActiveWindow(Window.get());
    QVERIFY(waitForModel());
  }

  void cleanup() { Window.reset(); }

  void sketchAFoldedAndFaultedSection()
  {
    sketchThreeBoundaries();
    QCOMPARE(model().layerCount(), 4);
    QCOMPARE(Window->blocksInView().size(), 4);
    QCOMPARE(Window->layerTable()->rowCount(), 4);

    // The upper two boundaries picked (a click on each, Shift for the
    // second) and folded into an anticline; the lowest stays as drawn.
    const double low = heightAt(model().boundaries[0], 500);
    Window->choosePen(SectionPen::Select);
    click(Point2(500, heightAt(model().boundaries[1], 500)));
    click(Point2(500, heightAt(model().boundaries[2], 500)), Qt::ShiftModifier);
    QCOMPARE(canvas()->selectedBoundaries(), (std::vector<int>{ 1, 2 }));
    const double middle = heightAt(model().boundaries[1], 500), top = heightAt(model().boundaries[2], 500);
    Window->choosePen(SectionPen::Fold);
    draw({ { 250, 330 }, { 375, 350 }, { 500, 370 }, { 625, 350 }, { 750, 330 } });
    QVERIFY(waitForModel());
    QVERIFY(Window->state().change.accepted);
    const SectionStroke& fold = document().strokes.back();
    QCOMPARE(fold.op, SectionOp::Fold);
    QVERIFY(!fold.allBoundaries);
    QCOMPARE(fold.boundaries, (std::vector<int>{ 1, 2 }));
    QCOMPARE(heightAt(model().boundaries[0], 500), low);
    QVERIFY(std::abs(heightAt(model().boundaries[1], 500) - (middle + 40)) < 1e-6);
    QVERIFY(std::abs(heightAt(model().boundaries[2], 500) - (top + 40)) < 1e-6);

    // A reverse fault: the curve, then the force pointing toward it from
    // the hanging wall's side, longer than layer 1 is thick: layer 1 is
    // torn in two blocks.
    Window->choosePen(SectionPen::Fault);
    draw({ { 380, 400 }, { 450, 200 }, { 520, 0 } });
    QVERIFY(!canvas()->waitingFor().isEmpty()); // (waiting for the force)
    draw({ { 780, 250 }, { 700, 250 }, { 620, 250 } });
    QVERIFY(waitForModel());
    QVERIFY(Window->state().change.accepted);
    QCOMPARE(model().faults.size(), std::size_t(1));
    QVERIFY(model().faults[0].reverse);
    QVERIFY(std::abs(model().faults[0].slip - 160) < 1e-9);
    const SectionStroke& fault = document().strokes.back();
    QCOMPARE(fault.forceFrom, Point2(780, 250));
    QCOMPARE(fault.forceTo, Point2(620, 250));
    QVERIFY(Window->blocksInView().contains("layer1-0") && Window->blocksInView().contains("layer1-1"));

    // A boundary that crosses the others: rejected by its rule, kept in the
    // document as drawn, the model as it was.
    const std::size_t blocks = Window->blocksInView().size();
    Window->choosePen(SectionPen::Boundary);
    draw({ { 0, 50 }, { 1000, 380 } });
    QVERIFY(waitForModel());
    QVERIFY(!Window->state().change.accepted);
    QCOMPARE(QString::fromStdString(Window->state().change.rule), QString("boundaries-cross"));
    QCOMPARE(document().strokes.size(), std::size_t(6));
    QCOMPARE(static_cast<std::size_t>(Window->blocksInView().size()), blocks);

    // A texture guide for layer 0 (picked with a click inside it), applied
    // with Enter.
    Window->choosePen(SectionPen::Select);
    click(Point2(150, 40));
    QCOMPARE(canvas()->selectedLayer(), 0);
    Window->choosePen(SectionPen::Texture);
    draw({ { 0, 30 }, { 500, 60 }, { 1000, 30 } });
    QTest::keyClick(canvas(), Qt::Key_Return);
    QVERIFY(waitForModel());
    const SectionStroke& texture = document().strokes.back();
    QCOMPARE(texture.op, SectionOp::Texture);
    QCOMPARE(texture.layer, 0);
    QCOMPARE(texture.guides.size(), std::size_t(1));
    QCOMPARE(model().textures.size(), std::size_t(1));

    // A river drawn on the block's top: in (x, z), projected onto it.
    Window->chooseFace(DrawView::Top);
    Window->choosePen(SectionPen::Draw);
    draw({ { 100, 100 }, { 400, 300 }, { 900, 350 } });
    QVERIFY(waitForModel());
    const SectionStroke& river = document().strokes.back();
    QCOMPARE(river.op, SectionOp::Draw);
    QCOMPARE(river.view, DrawView::Top);
    QVERIFY((river.points[1] - Point2(400, 300)).norm() < 1e-9);
    auto* drawings = vtkMultiBlockDataSet::SafeDownCast(Window->state().block->GetBlock(1));
    QVERIFY(drawings && drawings->GetNumberOfBlocks() == 1);
    double bounds[6];
    vtkDataSet::SafeDownCast(drawings->GetBlock(0))->GetBounds(bounds);
    QVERIFY(std::abs(bounds[2] - 400) < 2 && std::abs(bounds[3] - 400) < 2); // (on the top, y = height)

    // Layer 2's look set in the layer table: the block takes it.
    SectionLayer look;
    look.pattern = "limestone";
    look.color = "#3366cc";
    look.opacity = 0.6;
    Window->layerTable()->chooseLook(2, look);
    QVERIFY(waitForModel());
    QCOMPARE(Window->state().change.kind, SectionChange::Kind::SetLayer);
    QCOMPARE(document().layers.size(), std::size_t(3));
    QVERIFY(std::abs(layerField(2, "Color", 2) - 0.8) < 1e-9);
    QVERIFY(std::abs(layerField(2, "Opacity", 0) - 0.6) < 1e-9);
    QCOMPARE(Window->layerTable()->cellWidget(Window->layerTable()->rowOf(2), 2)->property("currentText").toString(),
      QString("limestone"));

    // The block exported in each format, every layer block in it.
    const std::filesystem::path folder = std::filesystem::temp_directory_path() / "studio-section-export";
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    for (const char* name : { "block.vtm", "block.ts", "block.obj", "block.gltf" })
    {
      const std::string path = (folder / name).string();
      Window->exportModel(path);
      std::ifstream in(path);
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      QVERIFY2(!text.empty(), name);
      for (const QString& block : Window->blocksInView())
        QVERIFY2(text.find(block.toStdString()) != std::string::npos, qPrintable(block + " in " + name));
    }
    {
      std::ifstream in((folder / "block.ts").string());
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      std::size_t surfaces = 0;
      for (std::size_t at = text.find("GOCAD TSurf"); at != std::string::npos; at = text.find("GOCAD TSurf", at + 1))
        ++surfaces;
      QCOMPARE(surfaces, static_cast<std::size_t>(Window->blocksInView().size()));
    }
    QVERIFY_EXCEPTION_THROWN(Window->exportModel((folder / "block.stl").string()), std::exception);
    std::filesystem::remove_all(folder);

    // The document saved and opened again in a new window: the same.
    const std::string saved = (std::filesystem::temp_directory_path() / "studio-section-session.json").string();
    Window->saveTo(saved);
    const SectionDocument back = readSectionDocument(saved);
    QCOMPARE(formatSectionDocument(back), formatSectionDocument(document()));
    const std::size_t shown = Window->blocksInView().size();
    Window->openDocument(saved);
    QVERIFY(waitForModel());
    QCOMPARE(static_cast<std::size_t>(Window->blocksInView().size()), shown);
    std::filesystem::remove(saved);
  }

  void undoAndRedoEachChange()
  {
    sketchThreeBoundaries();
    SectionLayer look;
    look.color = "#aa0000";
    Window->layerTable()->chooseLook(1, look);
    QVERIFY(waitForModel());
    QVERIFY(std::abs(layerField(1, "Color", 0) - 2.0 / 3.0) < 1e-9);
    // Ctrl+Z: the look as it was (the document's layers too), then the
    // last boundary.
    QTest::keyClick(Window.get(), Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(waitForModel());
    QVERIFY(Window->state().change.undo);
    QVERIFY(document().layers.empty());
    QTest::keyClick(Window.get(), Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(waitForModel());
    QCOMPARE(document().strokes.size(), std::size_t(2));
    QCOMPARE(model().layerCount(), 3);
    // Ctrl+Shift+Z: both back.
    QTest::keyClick(Window.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(waitForModel());
    QCOMPARE(model().layerCount(), 4);
    QTest::keyClick(Window.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(waitForModel());
    QCOMPARE(document().layers.size(), std::size_t(2));
    QVERIFY(Window->state().change.redo);
    QVERIFY(!Window->state().canRedo);
  }

  void memoryHoldsNoMoreThanTheHistory()
  {
    // Three boundaries, a fold and a fault drawn, all undone, over and over
    // (GEOSKETCH_STUDIO_MEMORY_STROKES strokes drawn, 60 unless told): the
    // history holds at most one round, so the memory after the first
    // rounds stays where it was.
    const int strokes = qEnvironmentVariableIsSet("GEOSKETCH_STUDIO_MEMORY_STROKES")
      ? qEnvironmentVariableIntValue("GEOSKETCH_STUDIO_MEMORY_STROKES")
      : 60;
    using geosketch::studiotest::residentKb;
    int drawn = 0, rounds = 0;
    long warm = 0;
    while (drawn < strokes)
    {
      sketchThreeBoundaries();
      Window->choosePen(SectionPen::Fold);
      draw({ { 250, 330 }, { 500, 370 }, { 750, 330 } });
      QVERIFY(waitForModel());
      Window->choosePen(SectionPen::Fault);
      draw({ { 380, 400 }, { 520, 0 } });
      draw({ { 780, 250 }, { 620, 250 } });
      QVERIFY(waitForModel());
      drawn += 6; // (a fault is two strokes)
      QCOMPARE(document().strokes.size(), std::size_t(5));
      for (int k = 0; k < 5; ++k)
      {
        QTest::keyClick(Window.get(), Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(waitForModel());
      }
      QCOMPARE(document().strokes.size(), std::size_t(0));
      if (++rounds == 3)
        warm = residentKb();
    }
    const long end = residentKb();
    qInfo("memory after %d strokes drawn and undone: %.1f MB; after the first 18: %.1f MB", drawn, end / 1024.0,
      warm / 1024.0);
    QVERIFY2(end - warm < 48 * 1024, "the memory grows with the changes made, not with the history");
  }

  void escapeDropsAFaultWaitingForItsForce()
  {
    sketchThreeBoundaries();
    Window->choosePen(SectionPen::Fault);
    draw({ { 400, 400 }, { 600, 0 } });
    QVERIFY(!canvas()->waitingFor().isEmpty());
    QTest::keyClick(canvas(), Qt::Key_Escape);
    QVERIFY(canvas()->waitingFor().isEmpty());
    // The next stroke is a fault curve again, not a force.
    draw({ { 400, 400 }, { 600, 0 } });
    QVERIFY(!canvas()->waitingFor().isEmpty());
    QTest::qWait(100);
    QVERIFY(waitForModel());
    QCOMPARE(document().strokes.size(), std::size_t(3));
    // Esc while the pen is down: no stroke.
    Window->choosePen(SectionPen::Boundary);
    QTest::mousePress(canvas(), Qt::LeftButton, Qt::NoModifier, canvas()->toWidget(Point2(0, 350)).toPoint());
    QMouseEvent move(QEvent::MouseMove, canvas()->toWidget(Point2(500, 350)), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(canvas(), &move);
    QTest::keyClick(canvas(), Qt::Key_Escape);
    QTest::mouseRelease(canvas(), Qt::LeftButton, Qt::NoModifier, canvas()->toWidget(Point2(1000, 350)).toPoint());
    QTest::qWait(100);
    QVERIFY(waitForModel());
    QCOMPARE(document().strokes.size(), std::size_t(3));
  }
};

int main(int argc, char** argv)
{
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  TestStudioSection test;
  return QTest::qExec(&test, argc, argv);
}

#include "TestStudioSection.moc"
