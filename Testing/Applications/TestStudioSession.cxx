// GeoSketch Studio driven as a user drives it, with Qt Test's mouse and
// keyboard events under the X display the suite runs with (Xvfb in CI): the
// E-W unconformity map of the paper's Fig. 11 sketched contact by contact
// with the rock palette, the series tree and the model checked after each;
// undo and redo with Ctrl+Z and Ctrl+Shift+Z; Esc cancelling a stroke; the
// wheel zooming and a middle-button drag panning without drawing.
#include "MapCanvas.h"
#include "SeriesTree.h"
#include "StudioWindow.h"

#include "MapDocumentIO.h"
#include "MapInterpretation.h"

#include "ResidentMemory.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkXMLMultiBlockDataReader.h"

#include <QAction>
#include <QComboBox>
#include <QInputDialog>
#include <QMimeData>
#include <QTimer>
#include <nlohmann/json.hpp>
#include <QSurfaceFormat>
#include <QtTest/QtTest>

#include <filesystem>
#include <fstream>
#include <set>
#include <memory>

using namespace geosketch;
using namespace geosketch::studio;

class TestStudioSession : public QObject
{
  Q_OBJECT

private:
  MapDocument Fig11;
  std::unique_ptr<StudioWindow> Window;

  /// Draws `stroke` with the mouse: press at its first point, a move to
  /// each next one, release at the last.
  void draw(const Stroke& stroke)
  {
    // (Events at sub-pixel positions, as a tablet gives them: QTest's
    // mouse functions take whole pixels.)
    MapCanvas* canvas = Window->canvas();
    auto send = [canvas](QEvent::Type type, const Point2& p, Qt::MouseButton button, Qt::MouseButtons buttons)
    {
      QMouseEvent event(type, canvas->toWidget(p), button, buttons, Qt::NoModifier);
      QApplication::sendEvent(canvas, &event);
    };
    send(QEvent::MouseButtonPress, stroke.points.front(), Qt::LeftButton, Qt::LeftButton);
    for (std::size_t i = 1; i < stroke.points.size(); ++i)
      send(QEvent::MouseMove, stroke.points[i], Qt::NoButton, Qt::LeftButton);
    send(QEvent::MouseButtonRelease, stroke.points.back(), Qt::LeftButton, Qt::NoButton);
  }

  bool waitForModel() { return QTest::qWaitFor([this] { return Window->upToDate(); }, 20000); }

  std::size_t strokesNow() const { return Window->state().document->strokes.size(); }

private Q_SLOTS:
  void initTestCase()
  {
    Fig11 = readMapDocument(GEOSKETCH_DATA_DIR "/maps/fig11-unconformity-step3.json");
    QVERIFY(Fig11.strokes.size() == 5);
  }

  void init()
  {
    MapDocument empty = Fig11;
    empty.strokes.clear();
    Window = std::make_unique<StudioWindow>(empty, std::string());
    Window->show();
    QVERIFY(QTest::qWaitForWindowExposed(Window.get()));
    // (Shortcuts go to the active window: with no window manager to make it
    // so, the application is told.)
    QApplication::setActiveWindow(Window.get());
    QVERIFY(waitForModel());
  }

  void cleanup() { Window.reset(); }

  void sketchTheUnconformityMapWithTheMouse()
  {
    // Each contact with its rock chosen in the palette, as a geologist
    // labels the region a contact closes.
    for (std::size_t i = 0; i < Fig11.strokes.size(); ++i)
    {
      const Stroke& s = Fig11.strokes[i];
      QVERIFY(s.pen == Pen::Contact && s.rock);
      Window->rockPalette()->setCurrentText(QString::fromStdString(*s.rock));
      Window->sidePicker()->setCurrentIndex(s.side == Side::Left ? 1 : s.side == Side::Right ? 2 : 0);
      draw(s);
      QVERIFY(waitForModel());
      QCOMPARE(strokesNow(), i + 1);
      QVERIFY(Window->state().change.accepted);
    }
    // Two series, the younger above the unconformity, each in age order: as
    // `interpret` reads the document itself.
    const MapInterpretation expected = interpretMap(Fig11);
    const MapInterpretation& got = *Window->state().interpretation;
    QCOMPARE(got.series.size(), expected.series.size());
    QCOMPARE(got.series.size(), std::size_t(2));
    for (std::size_t k = 0; k < got.series.size(); ++k)
    {
      QCOMPARE(QString::fromStdString(nlohmann::json(got.series[k].rocks).dump()),
        QString::fromStdString(nlohmann::json(expected.series[k].rocks).dump()));
      QCOMPARE(got.series[k].ordered, expected.series[k].ordered);
      QCOMPARE(got.series[k].parent, expected.series[k].parent);
    }
    // The tree shows them, youngest first in each series.
    QStringList shown;
    for (const SeriesOutcome& s : expected.series)
      for (auto it = s.rocks.rbegin(); it != s.rocks.rend(); ++it)
        shown << QString::fromStdString(*it);
    QCOMPARE(Window->seriesTree()->rocksShown(), shown);
    // A solid for every rock.
    QVERIFY(Window->state().solids);
    QCOMPARE(static_cast<std::size_t>(Window->state().solids->GetNumberOfBlocks()), expected.rocks.size());
    QCOMPARE(static_cast<std::size_t>(Window->rocksInView().size()), expected.rocks.size());
    // A rock unticked in the tree leaves the 3D view, and comes back ticked.
    QList<QTreeWidgetItem*> found = Window->seriesTree()->findItems("Limestone", Qt::MatchExactly | Qt::MatchRecursive);
    QCOMPARE(found.size(), 1);
    found[0]->setCheckState(0, Qt::Unchecked);
    QVERIFY(!Window->rocksInView().contains("Limestone"));
    QCOMPARE(static_cast<std::size_t>(Window->rocksInView().size()), expected.rocks.size() - 1);
    found[0]->setCheckState(0, Qt::Checked);
    QVERIFY(Window->rocksInView().contains("Limestone"));
    // The cut plane (toolbar): the vertical plane through the middle first,
    // the southern half removed.
    QAction* plane = nullptr;
    for (QAction* a : Window->findChildren<QAction*>())
      if (a->text() == "Cut plane")
        plane = a;
    QVERIFY(plane);
    const Box2& b = Fig11.map.bounds;
    QVERIFY(Window->viewLow()[1] < b.ymin + 1e-6 * b.height());
    plane->trigger();
    QVERIFY(Window->viewLow()[1] > b.ymin + 0.49 * b.height());
    plane->trigger();
    QVERIFY(Window->viewLow()[1] < b.ymin + 1e-6 * b.height());
    // Exported as `geosketch build` writes the model: a block per rock.
    const std::string vtm = QDir::tempPath().toStdString() + "/studio-session-" + std::to_string(QCoreApplication::applicationPid()) + ".vtm";
    Window->exportModel(vtm);
    vtkNew<vtkXMLMultiBlockDataReader> reader;
    reader->SetFileName(vtm.c_str());
    reader->Update();
    auto* blocks = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutput());
    QVERIFY(blocks);
    QCOMPARE(static_cast<std::size_t>(blocks->GetNumberOfBlocks()), expected.rocks.size());
    std::filesystem::remove_all(vtm.substr(0, vtm.size() - 4));
    std::filesystem::remove(vtm);
    // And as glTF: a named node and a mesh per rock.
    const std::string gltf = vtm.substr(0, vtm.size() - 4) + ".gltf";
    Window->exportModel(gltf);
    std::ifstream in(gltf);
    const nlohmann::json g = nlohmann::json::parse(in, nullptr, false);
    QVERIFY(g.is_object());
    QCOMPARE(g["meshes"].size(), expected.rocks.size());
    std::set<std::string> nodes, rocks;
    for (const auto& node : g["nodes"])
      nodes.insert(node.value("name", ""));
    for (const RockOutcome& rock : expected.rocks)
      rocks.insert(rock.name);
    QVERIFY(nodes == rocks);
    std::filesystem::remove(gltf);
    // Refine (toolbar): the same rocks at the high resolution, finer.
    auto cells = [this]
    {
      vtkIdType n = 0;
      vtkMultiBlockDataSet* solids = Window->state().solids;
      for (unsigned int k = 0; solids && k < solids->GetNumberOfBlocks(); ++k)
        if (auto* block = vtkDataSet::SafeDownCast(solids->GetBlock(k)))
          n += block->GetNumberOfCells();
      return n;
    };
    const vtkIdType coarse = cells();
    QAction* refine = nullptr;
    for (QAction* a : Window->findChildren<QAction*>())
      if (a->text() == "Refine")
        refine = a;
    QVERIFY(refine);
    refine->trigger();
    QVERIFY(waitForModel());
    QVERIFY(Window->state().refined);
    QCOMPARE(static_cast<std::size_t>(Window->state().solids->GetNumberOfBlocks()), expected.rocks.size());
    QVERIFY(cells() > 3 * coarse);
  }

  void undoAndRedoEachStroke()
  {
    for (const Stroke& s : { Fig11.strokes[0], Fig11.strokes[1] })
    {
      Window->rockPalette()->setCurrentText(QString::fromStdString(*s.rock));
      Window->sidePicker()->setCurrentIndex(s.side == Side::Left ? 1 : s.side == Side::Right ? 2 : 0);
      draw(s);
      QVERIFY(waitForModel());
    }
    QCOMPARE(strokesNow(), std::size_t(2));
    const std::size_t rocks = Window->state().interpretation->rocks.size();
    QTest::keyClick(Window.get(), Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(waitForModel());
    QCOMPARE(strokesNow(), std::size_t(1));
    QVERIFY(Window->state().change.undo);
    QVERIFY(Window->state().interpretation->rocks.size() < rocks);
    QTest::keyClick(Window.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(waitForModel());
    QCOMPARE(strokesNow(), std::size_t(2));
    QVERIFY(Window->state().change.redo);
    QCOMPARE(Window->state().interpretation->rocks.size(), rocks);
    // Nothing more to redo: the sketch stays.
    QTest::keyClick(Window.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(waitForModel());
    QCOMPARE(strokesNow(), std::size_t(2));
  }

  void aDipIsCorrectedByTyping()
  {
    // The hand-drawn Fig. 11 map as it is: its dip-strike symbols read from
    // the pen. Double-clicking one asks for its dip; the number typed
    // replaces what was read (the symbol's strokes give way to the
    // structure), and one undo brings the strokes back.
    Window.reset();
    const MapDocument drawn = readMapDocument(GEOSKETCH_DATA_DIR "/maps/drawn/fig11-unconformity-step3.json");
    Window = std::make_unique<StudioWindow>(drawn, std::string());
    Window->show();
    QVERIFY(QTest::qWaitForWindowExposed(Window.get()));
    QApplication::setActiveWindow(Window.get());
    QVERIFY(waitForModel());
    const MapInterpretation& before = *Window->state().interpretation;
    int symbol = -1;
    for (std::size_t k = 0; k < before.symbols.size() && symbol < 0; ++k)
      if (before.symbols[k].structure.type == StructureType::DipStrike && !before.symbols[k].strokes.empty())
        symbol = static_cast<int>(k);
    QVERIFY(symbol >= 0);
    const Point2 at = before.symbols[static_cast<std::size_t>(symbol)].structure.at;
    const std::size_t strokes = drawn.strokes.size();
    QTimer::singleShot(300,
      []
      {
        auto* dialog = qobject_cast<QInputDialog*>(QApplication::activeModalWidget());
        if (dialog)
        {
          dialog->setIntValue(77);
          dialog->accept();
        }
      });
    QTest::mouseDClick(Window->canvas(), Qt::LeftButton, Qt::NoModifier, Window->canvas()->toWidget(at).toPoint());
    QVERIFY(waitForModel());
    const MapDocument& after = *Window->state().document;
    QVERIFY(after.strokes.size() < strokes);
    QCOMPARE(after.structures.size(), drawn.structures.size() + 1);
    QCOMPARE(after.structures.back().dip, 77.0);
    QVERIFY((after.structures.back().at - at).norm() < 1e-9);
    bool typed = false;
    for (const SymbolOutcome& s : Window->state().interpretation->symbols)
      typed = typed || (s.strokes.empty() && s.structure.dip == 77.0);
    QVERIFY(typed);
    QApplication::setActiveWindow(Window.get()); // (the dialog had it)
    QTest::keyClick(Window.get(), Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(waitForModel());
    QCOMPARE(Window->state().document->strokes.size(), strokes);
    QCOMPARE(Window->state().document->structures.size(), drawn.structures.size());
  }

  void aPictureToTraceOver()
  {
    // A picture shown under the sketch over its extent (here the map's
    // western half), in map coordinates.
    QImage green(64, 64, QImage::Format_RGB32);
    green.fill(QColor(0, 200, 0));
    const QString path = QDir::tempPath() + "/studio-background-" + QString::number(QCoreApplication::applicationPid()) + ".png";
    QVERIFY(green.save(path));
    const Box2& b = Fig11.map.bounds;
    const Box2 west{ b.xmin, b.ymin, 0.5 * (b.xmin + b.xmax), b.ymax };
    QVERIFY(Window->setBackground(path.toStdString(), west));
    QFile::remove(path);
    MapCanvas* canvas = Window->canvas();
    const QImage shown = canvas->grab().toImage();
    const QPoint inWest = canvas->toWidget(Point2(b.xmin + 0.25 * b.width(), b.ymin + 0.5 * b.height())).toPoint();
    const QPoint inEast = canvas->toWidget(Point2(b.xmin + 0.75 * b.width(), b.ymin + 0.5 * b.height())).toPoint();
    QCOMPARE(shown.pixelColor(inWest), QColor(0, 200, 0));
    QCOMPARE(shown.pixelColor(inEast), QColor(Qt::white));
    QVERIFY(!Window->setBackground("/nonexistent/picture.png", west));
    QVERIFY(Window->setBackground("", west)); // (removed)
    QCOMPARE(canvas->grab().toImage().pixelColor(inWest), QColor(Qt::white));
  }

  void anotherDocumentOpened()
  {
    // Open (Ctrl+O) in the same window: the other map, its strokes and its
    // model, and nothing of the sketch before to undo.
    Window->rockPalette()->setCurrentText(QString::fromStdString(*Fig11.strokes[0].rock));
    draw(Fig11.strokes[0]);
    QVERIFY(waitForModel());
    const std::string fig14 = GEOSKETCH_DATA_DIR "/maps/fig14-complex.json";
    Window->openDocument(fig14);
    QVERIFY(waitForModel());
    const MapDocument expected = readMapDocument(fig14);
    QCOMPARE(Window->state().document->strokes.size(), expected.strokes.size());
    QCOMPARE(Window->state().interpretation->series.size(), interpretMap(expected).series.size());
    QVERIFY(Window->state().solids && Window->state().solids->GetNumberOfBlocks() > 0);
    QTest::keyClick(Window.get(), Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(waitForModel());
    QCOMPARE(Window->state().document->strokes.size(), expected.strokes.size());
  }

  void escapeCancelsAStroke()
  {
    MapCanvas* canvas = Window->canvas();
    const Stroke& s = Fig11.strokes[0];
    QTest::mousePress(canvas, Qt::LeftButton, Qt::NoModifier, canvas->toWidget(s.points.front()).toPoint());
    QMouseEvent move(QEvent::MouseMove, canvas->toWidget(s.points[1]), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(canvas, &move);
    QTest::keyClick(canvas, Qt::Key_Escape);
    QTest::mouseRelease(canvas, Qt::LeftButton, Qt::NoModifier, canvas->toWidget(s.points.back()).toPoint());
    QTest::qWait(200);
    QVERIFY(waitForModel());
    QCOMPARE(strokesNow(), std::size_t(0));
  }

  /// Drops the rock `rock` of the series tree on `target` (its upper or
  /// lower half), as a drag ends.
  void dropRock(const QString& rock, QTreeWidgetItem* target, bool lowerHalf)
  {
    SeriesTree* tree = Window->seriesTree();
    QTreeWidgetItem* item = tree->rockItem(rock);
    QVERIFY(item && target);
    tree->setCurrentItem(item);
    const QRect r = tree->visualItemRect(target);
    const QPoint at(r.center().x(), lowerHalf ? r.bottom() - 2 : r.top() + 2);
    // (As a drag delivers them: enter, move, drop, with the item's data.)
    std::unique_ptr<QMimeData> data(tree->model()->mimeData({ tree->currentIndex() }));
    QDragEnterEvent enter(at, Qt::MoveAction, data.get(), Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(tree->viewport(), &enter);
    QDragMoveEvent move(at, Qt::MoveAction, data.get(), Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(tree->viewport(), &move);
    QDropEvent drop(at, Qt::MoveAction, data.get(), Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(tree->viewport(), &drop);
  }

  void rocksDraggedInTheSeriesTreeSetTheAgeOrder()
  {
    // Three rocks in bands, no structure: their order is open until the
    // geologist drags them into it.
    MapDocument bands = Fig11;
    bands.strokes.clear();
    bands.structures.clear();
    bands.rocks.clear();
    bands.map.baseRock = "A";
    Window = std::make_unique<StudioWindow>(bands, std::string());
    Window->show();
    QVERIFY(QTest::qWaitForWindowExposed(Window.get()));
    QApplication::setActiveWindow(Window.get());
    QVERIFY(waitForModel());
    const double w = bands.map.bounds.width(), h = bands.map.bounds.height();
    for (const auto& [rock, y] : { std::pair<std::string, double>{ "B", 0.4 }, { "C", 0.7 } })
    {
      Stroke s;
      s.pen = Pen::Contact;
      s.rock = rock;
      s.points = { { bands.map.bounds.xmin, bands.map.bounds.ymin + y * h },
        { bands.map.bounds.xmin + 0.5 * w, bands.map.bounds.ymin + y * h + 0.02 * h },
        { bands.map.bounds.xmax, bands.map.bounds.ymin + y * h } };
      Window->rockPalette()->setCurrentText(QString::fromStdString(rock));
      draw(s);
      QVERIFY(waitForModel());
    }
    const MapInterpretation* in = Window->state().interpretation.get();
    QCOMPARE(in->series.size(), std::size_t(1));
    QVERIFY(!in->series[0].ordered);
    // A dropped on its series: the youngest.
    dropRock("A", Window->seriesTree()->seriesItem(in->series[0].id), false);
    QVERIFY(waitForModel());
    QVERIFY(Window->state().change.accepted);
    QCOMPARE(Window->state().document->column.size(), std::size_t(1));
    QCOMPARE(QString::fromStdString(Window->state().document->column[0].rocks.back()), QString("A"));
    QVERIFY(Window->state().interpretation->series[0].ordered);
    QCOMPARE(Window->seriesTree()->rocksShown().front(), QString("A"));
    // B dropped below the lower half of the oldest: now the oldest.
    const QStringList shown = Window->seriesTree()->rocksShown();
    const QString oldest = shown.back(), moved = shown[1] == oldest ? shown[0] : shown[1];
    dropRock(moved, Window->seriesTree()->rockItem(oldest), true);
    QVERIFY(waitForModel());
    QVERIFY(Window->state().change.accepted);
    QCOMPARE(Window->seriesTree()->rocksShown().back(), moved);
    QCOMPARE(QString::fromStdString(Window->state().document->column[0].rocks.front()), moved);

    // Ctrl+Z: the order before.
    QTest::keyClick(Window.get(), Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(waitForModel());
    QCOMPARE(Window->seriesTree()->rocksShown().back(), oldest);
  }

  void aDragTheSketchDisagreesWithIsRefused()
  {
    // Fig. 11: two series ordered by their dips. A rock of the upper series
    // dragged into the lower one, or an order the dips contradict: refused,
    // the column left as it was. Then a rock's look set in the palette.
    for (const Stroke& s : Fig11.strokes)
    {
      Window->rockPalette()->setCurrentText(QString::fromStdString(*s.rock));
      Window->sidePicker()->setCurrentIndex(s.side == Side::Left ? 1 : s.side == Side::Right ? 2 : 0);
      draw(s);
      QVERIFY(waitForModel());
    }
    const MapInterpretation* in = Window->state().interpretation.get();
    QCOMPARE(in->series.size(), std::size_t(2));
    // (Copies: the interpretation goes with the next state.)
    const SeriesOutcome lower = in->series[0].parent ? in->series[1] : in->series[0];
    const SeriesOutcome upper = in->series[0].parent ? in->series[0] : in->series[1];
    dropRock(QString::fromStdString(upper.rocks.front()), Window->seriesTree()->seriesItem(lower.id), false);
    QVERIFY(waitForModel());
    QVERIFY(!Window->state().change.accepted);
    QCOMPARE(QString::fromStdString(Window->state().change.rule), QString("column-disagreement"));
    QVERIFY(Window->state().document->column.empty());
    // The oldest of the lower series made its youngest: the dips say otherwise.
    dropRock(QString::fromStdString(lower.rocks.front()), Window->seriesTree()->seriesItem(lower.id), false);
    QVERIFY(waitForModel());
    QVERIFY(!Window->state().change.accepted);
    QVERIFY(Window->state().document->column.empty());

    // The palette: Shale's colour and pattern, which the model's block
    // takes; undone with Ctrl+Z.
    Window->chooseRock(std::string("Shale"));
    Window->chooseRockLook(std::string("#204080"), std::string("sandstone"));
    QVERIFY(waitForModel());
    const RockLegend* b = Window->state().document->findRock("Shale");
    QVERIFY(b && b->color == std::optional<std::string>("#204080") && b->pattern == std::optional<std::string>("sandstone"));
    vtkMultiBlockDataSet* solids = Window->state().solids;
    bool coloured = false;
    for (unsigned int k = 0; solids && k < solids->GetNumberOfBlocks(); ++k)
      if (solids->HasMetaData(k) && std::string(solids->GetMetaData(k)->Get(vtkCompositeDataSet::NAME())) == "Shale")
        if (vtkDataArray* c = vtkDataSet::SafeDownCast(solids->GetBlock(k))->GetFieldData()->GetArray("Color"))
          coloured = std::abs(c->GetComponent(0, 0) - 0x20 / 255.0) < 1e-6 && std::abs(c->GetComponent(0, 2) - 0x80 / 255.0) < 1e-6;
    QVERIFY(coloured);
    const std::optional<std::string> before = Fig11.findRock("Shale") ? Fig11.findRock("Shale")->color : std::nullopt;
    QTest::keyClick(Window.get(), Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(waitForModel());
    const RockLegend* undone = Window->state().document->findRock("Shale");
    QCOMPARE(undone ? undone->color : std::optional<std::string>(), before);
  }

  void memoryHoldsNoMoreThanTheHistory()
  {
    // The Fig. 11 map drawn, undone, partly redone and undone again, over
    // and over (GEOSKETCH_STUDIO_MEMORY_STROKES strokes drawn, 300 unless
    // told): the history holds at most the map's five strokes, so the
    // memory after the first rounds stays where it was.
    const int strokes = qEnvironmentVariableIsSet("GEOSKETCH_STUDIO_MEMORY_STROKES")
      ? qEnvironmentVariableIntValue("GEOSKETCH_STUDIO_MEMORY_STROKES")
      : 300;
    using geosketch::studiotest::residentKb;
    auto key = [this](Qt::KeyboardModifiers modifiers)
    {
      QTest::keyClick(Window.get(), Qt::Key_Z, modifiers);
      QVERIFY(waitForModel());
    };
    int drawn = 0, rounds = 0;
    long warm = 0;
    while (drawn < strokes)
    {
      for (const Stroke& s : Fig11.strokes)
      {
        Window->rockPalette()->setCurrentText(QString::fromStdString(*s.rock));
        Window->sidePicker()->setCurrentIndex(s.side == Side::Left ? 1 : s.side == Side::Right ? 2 : 0);
        draw(s);
        QVERIFY(waitForModel());
        ++drawn;
      }
      QCOMPARE(strokesNow(), Fig11.strokes.size());
      for (std::size_t k = 0; k < Fig11.strokes.size(); ++k)
        key(Qt::ControlModifier);
      key(Qt::ControlModifier | Qt::ShiftModifier);
      key(Qt::ControlModifier | Qt::ShiftModifier);
      QCOMPARE(strokesNow(), std::size_t(2));
      key(Qt::ControlModifier);
      key(Qt::ControlModifier);
      QCOMPARE(strokesNow(), std::size_t(0));
      if (++rounds == 6)
        warm = residentKb();
    }
    const long end = residentKb();
    qInfo("memory after %d strokes drawn, each undone (and some redone): %.1f MB; after the first %d: %.1f MB", drawn,
      end / 1024.0, 6 * static_cast<int>(Fig11.strokes.size()), warm / 1024.0);
    QVERIFY2(end - warm < 48 * 1024, "the memory grows with the changes made, not with the history");
  }

  void wheelZoomsAndMiddleDragPans()
  {
    MapCanvas* canvas = Window->canvas();
    const double before = canvas->mapUnitsPerPixel();
    const QPoint centre = canvas->rect().center();
    const Point2 under = canvas->toMap(centre);
    QWheelEvent wheel(QPointF(centre), QPointF(canvas->mapToGlobal(centre)), QPoint(), QPoint(0, 120), Qt::NoButton,
      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(canvas, &wheel);
    QVERIFY(canvas->mapUnitsPerPixel() < before); // zoomed in
    QVERIFY((canvas->toMap(centre) - under).norm() < 1e-9 * before * canvas->width()); // about the cursor
    const Point2 left = canvas->toMap(QPointF(0, 0));
    QTest::mousePress(canvas, Qt::MiddleButton, Qt::NoModifier, centre);
    QMouseEvent move(QEvent::MouseMove, QPointF(centre + QPoint(40, 0)), Qt::NoButton, Qt::MiddleButton, Qt::NoModifier);
    QApplication::sendEvent(canvas, &move);
    QTest::mouseRelease(canvas, Qt::MiddleButton, Qt::NoModifier, centre + QPoint(40, 0));
    QVERIFY(canvas->toMap(QPointF(0, 0)).x() < left.x()); // the map moved right under the pointer
    QTest::qWait(100);
    QCOMPARE(strokesNow(), std::size_t(0)); // nothing drawn
    // A stroke drawn zoomed in records the zoom (map units per pixel).
    Window->rockPalette()->setCurrentText(QString::fromStdString(*Fig11.strokes[0].rock));
    draw(Fig11.strokes[0]);
    QVERIFY(waitForModel());
    QCOMPARE(strokesNow(), std::size_t(1));
    QVERIFY(Window->state().document->strokes[0].zoom.has_value());
    QCOMPARE(*Window->state().document->strokes[0].zoom, canvas->mapUnitsPerPixel());
  }
};

int main(int argc, char** argv)
{
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  TestStudioSession test;
  return QTest::qExec(&test, argc, argv);
}

#include "TestStudioSession.moc"
