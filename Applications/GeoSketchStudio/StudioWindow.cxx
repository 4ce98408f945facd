#include "StudioWindow.h"

#include "Autosave.h"
#include "MapCanvas.h"
#include "ModelGltf.h"
#include "SeriesTree.h"
#include "SketchFiles.h"
#include "SketchMenus.h"

#include "Lithology.h"

#include "MapDocumentIO.h"
#include "OutputFiles.h"
#include "RockSolidFiles.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkCamera.h"
#include "vtkBoundingBox.h"
#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkImplicitPlaneRepresentation.h"
#include "vtkImplicitPlaneWidget2.h"
#include "vtkProperty.h"
#include "vtkCutBlockScene.h"
#include "vtkGeologicBlockScene.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkRenderer.h"

#include <QAction>
#include <QActionGroup>
#include <QColorDialog>
#include <QComboBox>
#include <QPushButton>
#include <QDoubleSpinBox>
#include <QInputDialog>
#include <QKeySequence>
#include <QLabel>
#include <QSlider>
#include <QSplitter>
#include <QToolBar>

#include <cmath>
#include <stdexcept>

namespace geosketch::studio
{
StudioWindow::StudioWindow(MapDocument document, std::string path, std::array<int, 3> resolution)
  : SketchWindow(std::move(path), tr("Map sketches (*.json)"),
      tr("VTK multiblock (*.vtm);;GOCAD TSurf (*.ts);;Wavefront OBJ (*.obj);;glTF (*.gltf)"), false)
{
  qRegisterMetaType<geosketch::Stroke>();
  qRegisterMetaType<geosketch::MapDocument>();
  qRegisterMetaType<geosketch::studio::SketchState>();
  qRegisterMetaType<geosketch::RockLegend>();
  qRegisterMetaType<std::vector<geosketch::ColumnSeries>>();
  setWindowTitle(tr("GeoSketch Studio"));

  Canvas = new MapCanvas;
  Canvas->setMap(document.map);
  Tree = new SeriesTree;
  // The cut-plane widget (drag the plane, its arrow points to the part
  // removed), as `geosketch view` has it.
  Plane = vtkSmartPointer<vtkImplicitPlaneRepresentation>::New();
  Plane->SetPlaceFactor(1.0);
  Plane->OutlineTranslationOff();
  Plane->ScaleEnabledOff();
  Plane->SetDrawOutline(true);
  Plane->GetPlaneProperty()->SetOpacity(0.15);
  Plane->GetSelectedPlaneProperty()->SetOpacity(0.25);
  PlaneWidget = vtkSmartPointer<vtkImplicitPlaneWidget2>::New();
  PlaneWidget->SetInteractor(RenderWindow->GetInteractor());
  PlaneWidget->SetRepresentation(Plane);
  OnPlane = vtkSmartPointer<vtkCallbackCommand>::New();
  OnPlane->SetClientData(this);
  OnPlane->SetCallback(
    [](vtkObject*, unsigned long, void* client, void*)
    {
      auto* self = static_cast<StudioWindow*>(client);
      self->Plane->GetOrigin(self->PlaneOrigin.data());
      self->Plane->GetNormal(self->PlaneNormal.data());
      if (self->CutScene)
        self->CutScene->SetCutPlane(self->PlaneOrigin.data(), self->PlaneNormal.data());
    });
  PlaneWidget->AddObserver(vtkCommand::InteractionEvent, OnPlane);

  auto* right = new QSplitter(Qt::Vertical);
  right->addWidget(View);
  right->addWidget(Tree);
  right->setStretchFactor(0, 3);
  right->setStretchFactor(1, 1);
  right->setSizes({ 560, 200 });
  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(Canvas);
  split->addWidget(right);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 1);
  split->setSizes({ 600, 680 });
  setCentralWidget(split);
  buildActions();

  Worker = new SessionWorker(std::move(document), resolution);
  connect(Worker, &SessionWorker::updated, this, &StudioWindow::sketchUpdated);
  connect(Canvas, &MapCanvas::strokeDrawn, this, &StudioWindow::strokeDrawn);
  connect(Canvas, &MapCanvas::structureActivated, this,
    [this](int symbol)
    {
      // A symbol drawn with the pen that takes a dip: its dip typed in.
      // (The canvas shows the interpretation's symbols in their order.)
      if (!State.interpretation || symbol < 0 || symbol >= static_cast<int>(State.interpretation->symbols.size()))
        return;
      const SymbolOutcome& s = State.interpretation->symbols[static_cast<std::size_t>(symbol)];
      if (s.strokes.empty() || !(s.structure.type == StructureType::DipStrike || isFault(s.structure.type)))
        return;
      bool ok = false;
      const int dip = QInputDialog::getInt(this, tr("Dip"), tr("The dip of this %1 (degrees):").arg(structureTypeName(s.structure.type)),
        s.dipMissing ? 30 : static_cast<int>(std::lround(s.structure.dip)), 0, 90, 1, &ok);
      if (ok)
        correctDip(symbol, dip);
    });
  connect(Tree, &SeriesTree::rockVisibilityChanged, this,
    [this](const QString& rock, bool visible)
    {
      if (visible)
        Hidden.remove(rock);
      else
        Hidden.insert(rock);
      showModel();
    });
  connect(Tree, &SeriesTree::columnRequested, this,
    [this](const std::vector<ColumnSeries>& column)
    { request("setColumn", Q_ARG(std::vector<geosketch::ColumnSeries>, column)); });
  startWorker(Worker);
  request("publish");
  resize(1280, 800);
}

void StudioWindow::buildActions()
{
  QToolBar* bar = addToolBar(tr("Pens"));
  auto* pens = new QActionGroup(this);
  struct PenAction
  {
    Pen pen;
    const char* name;
    const char* key;
  };
  for (const PenAction& p : { PenAction{ Pen::Contact, "Contact", "C" }, PenAction{ Pen::Symbol, "Symbol", "S" },
         PenAction{ Pen::Base, "Base", "B" }, PenAction{ Pen::Angle, "Angle", "A" }, PenAction{ Pen::Cut, "Cut", "X" } })
  {
    QAction* a = bar->addAction(tr(p.name));
    a->setCheckable(true);
    a->setShortcut(QKeySequence(p.key));
    a->setToolTip(tr("%1 pen (%2)").arg(tr(p.name), p.key));
    a->setChecked(p.pen == Pen::Contact);
    pens->addAction(a);
    const Pen pen = p.pen;
    connect(a, &QAction::triggered, this, [this, pen] { Canvas->setPen(pen); });
    PenActions.emplace_back(pen, a);
  }
  // The rock palette: the rock the next contact closes (one of the
  // sketch's or a new name typed in; "(new rock)": named by the modeller),
  // and which side of the stroke gets it.
  bar->addSeparator();
  bar->addWidget(new QLabel(tr(" Rock ")));
  Rock = new QComboBox;
  Rock->setEditable(true);
  Rock->setInsertPolicy(QComboBox::InsertAtBottom);
  Rock->setMinimumContentsLength(12);
  Rock->setToolTip(tr("The rock of the region the next contact closes"));
  Rock->addItem(tr("(new rock)"));
  connect(Rock, &QComboBox::currentTextChanged, this,
    [this](const QString& text)
    {
      if (text.isEmpty() || text == tr("(new rock)"))
        Canvas->setRock(std::nullopt);
      else
        Canvas->setRock(text.toStdString());
    });
  bar->addWidget(Rock);
  // The rock's look in the legend: its colour and pattern.
  RockColor = new QPushButton;
  RockColor->setToolTip(tr("The rock's colour (click to change)"));
  RockColor->setMinimumWidth(32);
  connect(RockColor, &QPushButton::clicked, this,
    [this]
    {
      const std::optional<RockLegend> rock = paletteRock();
      if (!rock)
        return;
      const QColor c = QColorDialog::getColor(RockColor->palette().button().color(), this,
        tr("The colour of %1").arg(QString::fromStdString(rock->name)));
      if (c.isValid())
        chooseRockLook(c.name().toStdString(), rock->pattern);
    });
  bar->addWidget(RockColor);
  RockPattern = new QComboBox;
  RockPattern->addItem(tr("(no pattern)"));
  for (const std::string& n : lithologyNames())
    RockPattern->addItem(QString::fromStdString(n));
  RockPattern->setToolTip(tr("The rock's pattern (lithology)"));
  connect(RockPattern, qOverload<int>(&QComboBox::activated), this,
    [this](int index)
    {
      const std::optional<RockLegend> rock = paletteRock();
      if (!rock)
        return;
      std::optional<std::string> pattern;
      if (index > 0)
        pattern = RockPattern->itemText(index).toStdString();
      chooseRockLook(rock->color, pattern);
    });
  bar->addWidget(RockPattern);
  connect(Rock, &QComboBox::currentTextChanged, this, [this] { showPaletteRock(); });
  SidePicker = new QComboBox;
  SidePicker->addItems({ tr("smaller side"), tr("left"), tr("right") });
  SidePicker->setToolTip(tr("Which region of the stroke gets the rock: the smaller, or the one left or right of the drawing direction"));
  connect(SidePicker, qOverload<int>(&QComboBox::currentIndexChanged), this,
    [this](int index) { Canvas->setSide(index == 1 ? Side::Left : index == 2 ? Side::Right : Side::Unspecified); });
  bar->addWidget(SidePicker);
  bar->addSeparator();
  const SketchActions actions = addSketchMenus(this, bar, tr("Export the model (.vtm, .ts or .obj as geosketch build writes it, or .gltf) (Ctrl+E)"), tr("A picture to trace over (a scanned map, a photograph of an outcrop) and its extent"));
  connect(actions.undo, &QAction::triggered, this, &StudioWindow::undo);
  connect(actions.redo, &QAction::triggered, this, &StudioWindow::redo);
  connect(actions.open, &QAction::triggered, this, &StudioWindow::open);
  connect(actions.save, &QAction::triggered, this, &StudioWindow::save);
  connect(actions.exportModel, &QAction::triggered, this, &StudioWindow::exportAs);
  connect(actions.screenshot, &QAction::triggered, this, &StudioWindow::exportScreenshot);
  connect(actions.background, &QAction::triggered, this, &StudioWindow::chooseBackground);
  QAction* refineAction = bar->addAction(tr("Refine"));
  refineAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  refineAction->setToolTip(tr("Mesh the model at 100 x 100 x 36 for a closer look (until the next stroke; Ctrl+R)"));
  connect(refineAction, &QAction::triggered, this, &StudioWindow::refine);
  QAction* fitAction = bar->addAction(tr("Fit"));
  fitAction->setShortcut(QKeySequence(Qt::Key_Home));
  connect(fitAction, &QAction::triggered, Canvas, &MapCanvas::fit);

  // The 3D view: the cut along the sketched line, the exploded view, z.
  addToolBarBreak(); // (the view's tools on a row of their own)
  QToolBar* view = addToolBar(tr("View"));
  CutAction = view->addAction(tr("Cut along the line"));
  CutAction->setCheckable(true);
  CutAction->setChecked(true);
  CutAction->setToolTip(tr("Show the model cut along the last cutting line drawn (the part on its right removed)"));
  connect(CutAction, &QAction::toggled, this, [this] { showModel(); });
  PlaneAction = view->addAction(tr("Cut plane"));
  PlaneAction->setCheckable(true);
  PlaneAction->setChecked(false);
  PlaneAction->setToolTip(tr("Cut the model with a plane you drag in the 3D view (its arrow points to the part removed)"));
  connect(PlaneAction, &QAction::toggled, this, [this] { showModel(); });
  view->addWidget(new QLabel(tr(" Explode ")));
  Explode = new QSlider(Qt::Horizontal);
  Explode->setRange(0, 100);
  Explode->setValue(0);
  Explode->setMaximumWidth(160);
  Explode->setToolTip(tr("Pull the rocks apart vertically, in age order"));
  connect(Explode, &QSlider::valueChanged, this, [this] { showModel(); });
  view->addWidget(Explode);
  view->addWidget(new QLabel(tr(" Z x ")));
  ZScale = new QDoubleSpinBox;
  ZScale->setRange(1, 20);
  ZScale->setSingleStep(0.5);
  ZScale->setValue(1);
  ZScale->setToolTip(tr("Vertical exaggeration"));
  connect(ZScale, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] { showModel(); });
  view->addWidget(ZScale);
}

void StudioWindow::choosePen(Pen pen)
{
  for (const auto& [p, action] : PenActions)
    if (p == pen)
      action->setChecked(true);
  Canvas->setPen(pen);
}

void StudioWindow::chooseRock(const std::optional<std::string>& rock)
{
  Rock->setCurrentText(rock ? QString::fromStdString(*rock) : tr("(new rock)"));
}

void StudioWindow::chooseSide(Side side)
{
  SidePicker->setCurrentIndex(side == Side::Left ? 1 : side == Side::Right ? 2 : 0);
}

std::optional<RockLegend> StudioWindow::paletteRock() const
{
  const QString text = Rock->currentText();
  if (!State.document || !State.interpretation || text.isEmpty() || text == tr("(new rock)"))
    return std::nullopt;
  const std::string name = text.toStdString();
  if (const RockLegend* entry = State.document->findRock(name))
    return *entry;
  for (const RockOutcome& r : State.interpretation->rocks)
    if (r.name == name)
    {
      RockLegend rock;
      rock.name = name;
      return rock;
    }
  return std::nullopt; // (a name typed for the next contact: no rock yet)
}

void StudioWindow::showPaletteRock()
{
  const std::optional<RockLegend> rock = paletteRock();
  RockColor->setEnabled(rock.has_value());
  RockPattern->setEnabled(rock.has_value());
  QColor shown = palette().button().color();
  if (rock)
  {
    // (The colour the model gives it, as its block carries it; the
    // legend's when the rock has no solid yet.)
    vtkMultiBlockDataSet* solids = State.solids;
    for (unsigned int b = 0; solids && b < solids->GetNumberOfBlocks(); ++b)
      if (const char* name = solids->HasMetaData(b) ? solids->GetMetaData(b)->Get(vtkCompositeDataSet::NAME()) : nullptr;
          name && rock->name == name)
        if (auto* block = vtkDataSet::SafeDownCast(solids->GetBlock(b)))
          if (vtkDataArray* c = block->GetFieldData()->GetArray("Color"); c && c->GetNumberOfComponents() == 3)
            shown = QColor::fromRgbF(c->GetComponent(0, 0), c->GetComponent(0, 1), c->GetComponent(0, 2));
    if (rock->color)
      shown = QColor(QString::fromStdString(*rock->color));
  }
  RockColor->setStyleSheet(rock ? QString("background-color: %1").arg(shown.name()) : QString());
  RockColor->setText(rock ? QString() : tr("-"));
  RockPattern->setCurrentIndex(rock && rock->pattern ? std::max(0, RockPattern->findText(QString::fromStdString(*rock->pattern))) : 0);
}

void StudioWindow::chooseRockLook(const std::optional<std::string>& color, const std::optional<std::string>& pattern)
{
  std::optional<RockLegend> rock = paletteRock();
  if (!rock)
    return;
  rock->color = color;
  rock->pattern = pattern;
  request("setRock", Q_ARG(geosketch::RockLegend, *rock));
}

void StudioWindow::strokeDrawn(const Stroke& stroke)
{
  // (Shown at once; the model follows.)
  Shown.push_back(stroke);
  ShownAccepted.push_back(true);
  Canvas->setStrokes(Shown, ShownAccepted);
  request("addStroke", Q_ARG(geosketch::Stroke, stroke));
}

void StudioWindow::correctDip(int symbol, double dip)
{
  request("correctDip", Q_ARG(int, symbol), Q_ARG(double, dip));
}

void StudioWindow::openDocument(const std::string& path)
{
  MapDocument document = readMapDocument(path);
  if (const std::optional<MapDocument> saved = recoverAutosave(path, document))
  {
    document = *saved;
    Status->setText(tr("Recovered the unsaved sketch of %1").arg(QString::fromStdString(path)));
  }
  Canvas->setMap(document.map);
  Shown.clear();
  ShownAccepted.clear();
  Canvas->setStrokes(Shown, ShownAccepted);
  Canvas->setStructures({}, {});
  Path = path;
  AutosaveKey = path;
  CameraPlaced = false;
  PlaneSet = false;
  request("reset", Q_ARG(geosketch::MapDocument, document));
}

void StudioWindow::refine()
{
  Status->setText(tr("Meshing the model at 100 x 100 x 36 ..."));
  request("refine");
}

void StudioWindow::undo()
{
  request("undo");
}

void StudioWindow::redo()
{
  request("redo");
}

void StudioWindow::sketchUpdated(const SketchState& state)
{
  const qint64 requested = answered();
  const bool first = !State.document;
  State = state;
  if (Requested.empty())
  {
    // (Every stroke drawn is in the document now: shown as it was taken.)
    Shown = state.document->strokes;
    ShownAccepted.assign(Shown.size(), true);
    for (const StrokeOutcome& o : state.interpretation->strokes)
      if (o.index >= 0 && o.index < static_cast<int>(Shown.size()))
        ShownAccepted[static_cast<std::size_t>(o.index)] = o.accepted;
    Canvas->setStrokes(Shown, ShownAccepted);
    // The structures read (symbols as they were recognized, typed ones),
    // drawn clean over the symbols' strokes.
    std::vector<Structure> structures;
    std::vector<int> drawnFrom;
    std::vector<bool> missing;
    for (const SymbolOutcome& symbol : state.interpretation->symbols)
    {
      structures.push_back(symbol.structure);
      missing.push_back(symbol.dipMissing);
      drawnFrom.insert(drawnFrom.end(), symbol.strokes.begin(), symbol.strokes.end());
    }
    Canvas->setStructures(structures, drawnFrom, missing);
  }
  Tree->setInterpretation(*state.interpretation, Hidden, state.document->column);
  for (const RockOutcome& rock : state.interpretation->rocks)
    if (Rock->findText(QString::fromStdString(rock.name)) < 0)
      Rock->addItem(QString::fromStdString(rock.name));
  showModel();
  if (state.changed && AutosaveKey)
  {
    try
    {
      autosave(*state.document, *AutosaveKey);
    }
    catch (const std::exception& e)
    {
      Status->setText(tr("The sketch could not be autosaved: %1").arg(QString::fromStdString(e.what())));
    }
  }
  if (state.refined)
    Status->setText(tr("The model at 100 x 100 x 36 (until the next change)"));
  showPaletteRock();
  if (state.changed && state.change.kind == SketchChange::Kind::SetColumn)
  {
    const SketchChange& c = state.change;
    if (c.undo || c.redo)
      Status->setText(c.undo ? tr("The age order undone") : tr("The age order redone"));
    else if (c.accepted)
      Status->setText(tr("The age order set: %1 series modelled again").arg(c.seriesSolved.size()));
    else
      Status->setText(tr("The rock cannot go there (%1): %2")
                        .arg(QString::fromStdString(c.rule), QString::fromStdString(c.message)));
  }
  else if (state.changed && state.change.kind == SketchChange::Kind::SetRock)
    Status->setText(tr("The rock's look set"));
  else if (state.changed)
  {
    const SketchChange& c = state.change;
    if (c.accepted)
      Status->setText(tr("Stroke %1 accepted: %2 of the rocks made again").arg(c.index).arg(c.rocksRebuilt.size()));
    else
    {
      Status->setText(tr("Stroke %1 rejected (%2): %3")
                        .arg(c.index)
                        .arg(QString::fromStdString(c.rule), QString::fromStdString(c.message)));
      Canvas->flash(c.index);
    }
  }
  modelShown(requested, first);
}

void StudioWindow::showModel()
{
  vtkCamera* camera = Renderer->GetActiveCamera();
  vtkNew<vtkCamera> kept;
  kept->DeepCopy(camera);
  Renderer->RemoveAllViewProps();
  Shown3D = nullptr;
  vtkMultiBlockDataSet* all = CutAction->isChecked() && State.cutSolids ? State.cutSolids.Get() : State.solids.Get();
  // The rocks ticked in the tree.
  vtkNew<vtkMultiBlockDataSet> visible;
  vtkMultiBlockDataSet* solids = all;
  if (all && !Hidden.isEmpty())
  {
    for (unsigned int b = 0; b < all->GetNumberOfBlocks(); ++b)
    {
      const char* name = all->HasMetaData(b) ? all->GetMetaData(b)->Get(vtkCompositeDataSet::NAME()) : nullptr;
      if (name && Hidden.contains(QString::fromUtf8(name)))
        continue;
      const unsigned int k = visible->GetNumberOfBlocks();
      visible->SetBlock(k, all->GetBlock(b));
      if (name)
        visible->GetMetaData(k)->Set(vtkCompositeDataSet::NAME(), name);
    }
    solids = visible;
  }
  InView.clear();
  for (unsigned int b = 0; solids && b < solids->GetNumberOfBlocks(); ++b)
    if (solids->HasMetaData(b) && solids->GetMetaData(b)->Get(vtkCompositeDataSet::NAME()))
      InView << QString::fromUtf8(solids->GetMetaData(b)->Get(vtkCompositeDataSet::NAME()));
  if (solids && solids->GetNumberOfBlocks() > 0)
  {
    // The exploded view's gap: up to a quarter of the model's height a rock.
    const double height = State.document->map.top - State.document->map.bottom;
    const double gap = 0.25 * height * Explode->value() / Explode->maximum();
    if (gap == 0 && ZScale->value() == 1 && !PlaneAction->isChecked())
    {
      // (The block as it is: the rocks' own actors, no filters to run.)
      CutScene = nullptr;
      Shown3D = solids;
      vtkNew<vtkGeologicBlockScene> scene;
      scene->SetSolids(solids);
      scene->Populate(Renderer);
    }
    else
    {
      CutScene = vtkSmartPointer<vtkCutBlockScene>::New();
      CutScene->SetSolids(solids);
      CutScene->SetZScale(ZScale->value());
      CutScene->SetGap(gap);
      double bounds[6];
      CutScene->GetBounds(bounds);
      if (!PlaneSet)
      {
        // The first cut: the vertical plane through the middle, the
        // southern half removed, as `geosketch view` starts.
        PlaneOrigin = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]) };
        PlaneNormal = { 0, -1, 0 };
        PlaneSet = true;
      }
      CutScene->SetCutPlane(PlaneOrigin.data(), PlaneNormal.data());
      CutScene->SetCutEnabled(PlaneAction->isChecked());
      CutScene->Populate(Renderer);
      Shown3D = CutScene->GetRocks();
      Plane->PlaceWidget(bounds);
      Plane->SetOrigin(PlaneOrigin.data());
      Plane->SetNormal(PlaneNormal.data());
    }
    PlaneWidget->SetEnabled(PlaneAction->isChecked() ? 1 : 0);
    if (CameraPlaced)
      camera->DeepCopy(kept); // (the view the user chose stays)
    CameraPlaced = true;
  }
  // (Rendered here, once: the widget shows what was rendered.)
  RenderWindow->Render();
}

std::array<double, 3> StudioWindow::viewLow() const
{
  vtkBoundingBox box;
  for (unsigned int b = 0; Shown3D && b < Shown3D->GetNumberOfBlocks(); ++b)
    if (auto* block = vtkDataSet::SafeDownCast(Shown3D->GetBlock(b)); block && block->GetNumberOfPoints() > 0)
      box.AddBounds(block->GetBounds());
  const double* low = box.GetMinPoint();
  return { low[0], low[1], low[2] };
}

Box2 StudioWindow::sketchBox() const
{
  return State.document->map.bounds;
}

void StudioWindow::showBackground(const QImage& image, const Box2& extent)
{
  Canvas->setBackground(image, extent);
}

void StudioWindow::saveTo(const std::string& path) const
{
  if (!State.document)
    throw std::runtime_error("there is no sketch yet");
  writeMapDocument(*State.document, path);
}

void StudioWindow::exportModel(const std::string& path) const
{
  vtkMultiBlockDataSet* solids = CutAction->isChecked() && State.cutSolids ? State.cutSolids.Get() : State.solids.Get();
  if (!solids || solids->GetNumberOfBlocks() == 0)
    throw std::runtime_error("there is no model yet: no series of the sketch could be modelled");
  if (cli::extensionOf(path) == ".gltf")
    cli::writeFilesAtomically({ { path, modelGltf(solids) } });
  else
    cli::writeRockSolids(solids, path);
}
}
