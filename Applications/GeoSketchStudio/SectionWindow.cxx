#include "SectionWindow.h"

#include "Autosave.h"
#include "LayerTable.h"
#include "SketchFiles.h"
#include "SketchMenus.h"

#include "LithologyPatterns.h"
#include "RockColors.h"
#include "OutputFiles.h"
#include "RockSolidFiles.h"
#include "SectionModelFiles.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkCamera.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkInformation.h"
#include "vtkLayerCakeScene.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkRenderer.h"

#include <QAction>
#include <QActionGroup>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QKeySequence>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QToolBar>

#include <stdexcept>

namespace geosketch::studio
{
SectionWindow::SectionWindow(SectionDocument document, std::string path)
  : SketchWindow(std::move(path), tr("Section sketches (*.json)"),
      tr("VTK multiblock (*.vtm);;GOCAD TSurf (*.ts);;glTF (*.gltf);;Wavefront OBJ (*.obj)"), true)
{
  qRegisterMetaType<geosketch::SectionStroke>();
  qRegisterMetaType<geosketch::SectionDocument>();
  qRegisterMetaType<geosketch::SectionLayer>();
  qRegisterMetaType<geosketch::studio::SectionState>();
  setWindowTitle(tr("GeoSketch Studio: section"));

  Canvas = new SectionCanvas;
  Canvas->setSection(document.section);
  Layers = new LayerTable;
  // (Translucent layers are drawn by depth peeling, which multisampled
  // framebuffers do not take.)
  RenderWindow->SetMultiSamples(0);

  auto* right = new QSplitter(Qt::Vertical);
  right->addWidget(View);
  right->addWidget(Layers);
  right->setStretchFactor(0, 3);
  right->setStretchFactor(1, 1);
  right->setSizes({ 520, 240 });
  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(Canvas);
  split->addWidget(right);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 1);
  split->setSizes({ 640, 640 });
  setCentralWidget(split);
  buildActions();

  Worker = new SectionWorker(std::move(document));
  connect(Worker, &SectionWorker::updated, this, &SectionWindow::sketchUpdated);
  connect(Canvas, &SectionCanvas::strokeDrawn, this, &SectionWindow::strokeDrawn);
  connect(Canvas, &SectionCanvas::stateChanged, this,
    [this]
    {
      const QString waiting = Canvas->waitingFor();
      if (!waiting.isEmpty())
        Status->setText(waiting);
      else if (Canvas->selectedLayer() >= 0)
        Status->setText(tr("Layer %1 selected: the Texture pen guides its pattern").arg(Canvas->selectedLayer()));
      else if (!Canvas->selectedBoundaries().empty())
      {
        QStringList names;
        for (int k : Canvas->selectedBoundaries())
          names << QString::number(k);
        Status->setText(tr("Boundary %1 selected: the Fold pen folds only these, the Redraw pen redraws one")
                          .arg(names.join(", ")));
      }
    });
  connect(Layers, &LayerTable::layerChanged, this,
    [this](int layer, const SectionLayer& look)
    { request("setLayer", Q_ARG(int, layer), Q_ARG(geosketch::SectionLayer, look)); });
  startWorker(Worker);
  request("publish");
  resize(1280, 800);
}

void SectionWindow::buildActions()
{
  QToolBar* bar = addToolBar(tr("Pens"));
  auto* pens = new QActionGroup(this);
  struct PenAction
  {
    SectionPen pen;
    const char* name;
    const char* key;
    const char* tip;
  };
  for (const PenAction& p : {
         PenAction{ SectionPen::Select, "Select", "V", "Click a boundary (Shift: add another) or a layer" },
         PenAction{ SectionPen::Boundary, "Boundary", "B", "Draw a new layer boundary across the section" },
         PenAction{ SectionPen::Redraw, "Redraw", "R", "Draw the selected boundary (or the nearest) anew" },
         PenAction{ SectionPen::Fold, "Fold", "F", "Fold the selected boundaries (none selected: all) by a stroke" },
         PenAction{ SectionPen::Fault, "Fault", "T", "Draw the fault, then its force vector on one side" },
         PenAction{ SectionPen::Texture, "Texture", "G",
           "Guide the selected layer's pattern: one guide (Enter) or two (squeezed between)" },
         PenAction{ SectionPen::Draw, "Draw", "D", "Draw on a face of the block (rivers, notes): projected onto it" } })
  {
    QAction* a = bar->addAction(tr(p.name));
    a->setCheckable(true);
    a->setShortcut(QKeySequence(p.key));
    a->setToolTip(tr("%1 (%2)").arg(tr(p.tip), p.key));
    a->setChecked(p.pen == SectionPen::Boundary);
    pens->addAction(a);
    const SectionPen pen = p.pen;
    connect(a, &QAction::triggered, this, [this, pen] { Canvas->setPen(pen); });
    PenActions.emplace_back(pen, a);
  }
  bar->addSeparator();
  bar->addWidget(new QLabel(tr(" Draw on ")));
  FacePicker = new QComboBox;
  FacePicker->addItems({ tr("top"), tr("front"), tr("side") }); // (DrawView's order)
  FacePicker->setCurrentIndex(static_cast<int>(DrawView::Front));
  FacePicker->setToolTip(tr("The face of the block the Draw pen draws on"));
  connect(FacePicker, qOverload<int>(&QComboBox::currentIndexChanged), this,
    [this](int index) { Canvas->setFace(static_cast<DrawView>(index)); });
  bar->addWidget(FacePicker);
  ColorButton = new QPushButton;
  ColorButton->setToolTip(tr("The Draw pen's colour"));
  connect(ColorButton, &QPushButton::clicked, this,
    [this]
    {
      const QColor c = QColorDialog::getColor(QColor(ColorButton->text()), this, tr("The Draw pen's colour"));
      if (c.isValid())
        chooseDrawColor(c.name().toStdString());
    });
  bar->addWidget(ColorButton);
  WidthBox = new QDoubleSpinBox;
  WidthBox->setRange(0.5, 20);
  WidthBox->setSingleStep(0.5);
  WidthBox->setToolTip(tr("The Draw pen's width (pixels)"));
  connect(WidthBox, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double w) { Canvas->setDrawWidth(w); });
  bar->addWidget(WidthBox);
  chooseDrawColor("#1f5fd1");
  chooseDrawWidth(3);

  bar->addSeparator();
  const SketchActions actions = addSketchMenus(this, bar, tr("Export the block (.vtm, .gltf, or .obj with its patterns, as geosketch section writes it; or .ts, a TSURF per layer block) (Ctrl+E)"), tr("A picture to trace over (a photograph of an outcrop, a scanned section) and its extent"));
  connect(actions.undo, &QAction::triggered, this, [this] { request("undo"); });
  connect(actions.redo, &QAction::triggered, this, [this] { request("redo"); });
  connect(actions.open, &QAction::triggered, this, &SectionWindow::open);
  connect(actions.save, &QAction::triggered, this, &SectionWindow::save);
  connect(actions.exportModel, &QAction::triggered, this, &SectionWindow::exportAs);
  connect(actions.screenshot, &QAction::triggered, this, &SectionWindow::exportScreenshot);
  connect(actions.background, &QAction::triggered, this, &SectionWindow::chooseBackground);
  QAction* fitAction = bar->addAction(tr("Fit"));
  fitAction->setShortcut(QKeySequence(Qt::Key_Home));
  connect(fitAction, &QAction::triggered, Canvas, &SectionCanvas::fit);

  addToolBarBreak();
  QToolBar* view = addToolBar(tr("View"));
  view->addWidget(new QLabel(tr(" 3D view ")));
  ViewPicker = new QComboBox;
  ViewPicker->addItems({ tr("front"), tr("from above, front right") }); // (vtkLayerCakeScene's views)
  ViewPicker->setCurrentIndex(vtkLayerCakeScene::Iso);
  connect(ViewPicker, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { showModel(); });
  view->addWidget(ViewPicker);
  OutlinesAction = view->addAction(tr("Outlines"));
  OutlinesAction->setCheckable(true);
  OutlinesAction->setChecked(true);
  OutlinesAction->setToolTip(tr("Draw the blocks' edges"));
  connect(OutlinesAction, &QAction::toggled, this, [this] { showModel(); });
}

void SectionWindow::choosePen(SectionPen pen)
{
  for (const auto& [p, action] : PenActions)
    if (p == pen)
      action->setChecked(true);
  Canvas->setPen(pen);
}

void SectionWindow::chooseFace(DrawView face)
{
  FacePicker->setCurrentIndex(static_cast<int>(face));
}

void SectionWindow::chooseDrawColor(const std::string& color)
{
  const QString name = QString::fromStdString(color);
  ColorButton->setText(name);
  ColorButton->setStyleSheet(QString("background-color: %1").arg(QColor(name).isValid() ? name : "#000000"));
  Canvas->setDrawColor(color);
}

void SectionWindow::chooseDrawWidth(double width)
{
  WidthBox->setValue(width);
  Canvas->setDrawWidth(width); // (a value the box rounds is still drawn as given)
}

void SectionWindow::strokeDrawn(const SectionStroke& stroke)
{
  request("addStroke", Q_ARG(geosketch::SectionStroke, stroke));
}

void SectionWindow::sketchUpdated(const SectionState& state)
{
  const qint64 requested = answered();
  const bool first = !State.document;
  State = state;
  Canvas->setSketch(state.document, state.model, Requested.empty());
  // The layer table: the looks of the document, colours as drawn.
  const int layers = state.model->layerCount();
  std::vector<QColor> shown;
  for (int k = 0; k < layers; ++k)
  {
    const SectionLayer look = k < static_cast<int>(state.document->layers.size()) ? state.document->layers[static_cast<std::size_t>(k)] : SectionLayer{};
    std::array<double, 3> rgb = defaultLayerColor(look.pattern ? &*look.pattern : nullptr, k);
    if (look.color)
      if (const auto parsed = parseHexColor(*look.color))
        rgb = *parsed;
    shown.push_back(QColor::fromRgbF(rgb[0], rgb[1], rgb[2]));
  }
  Layers->setLayers(layers, state.document->layers, shown);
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
  if (state.changed)
  {
    const SectionChange& c = state.change;
    const QString what = c.kind == SectionChange::Kind::SetLayer ? tr("Layer %1's look").arg(c.index)
                                                                  : tr("Stroke %1").arg(c.index);
    if (c.undo)
      Status->setText(tr("%1 undone").arg(what));
    else if (c.redo)
      Status->setText(tr("%1 redone").arg(what));
    else if (c.accepted)
      Status->setText(tr("%1 applied: %2 layers").arg(what).arg(layers));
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

void SectionWindow::showModel()
{
  vtkCamera* camera = Renderer->GetActiveCamera();
  vtkNew<vtkCamera> kept;
  kept->DeepCopy(camera);
  Renderer->RemoveAllViewProps();
  InView.clear();
  vtkMultiBlockDataSet* layers = State.block ? vtkMultiBlockDataSet::SafeDownCast(State.block->GetBlock(0)) : nullptr;
  for (unsigned int b = 0; layers && b < layers->GetNumberOfBlocks(); ++b)
    if (layers->HasMetaData(b) && layers->GetMetaData(b)->Get(vtkCompositeDataSet::NAME()))
      InView << QString::fromUtf8(layers->GetMetaData(b)->Get(vtkCompositeDataSet::NAME()));
  if (State.block)
  {
    vtkNew<vtkLayerCakeScene> scene;
    scene->SetModel(State.block);
    scene->SetView(ViewPicker->currentIndex());
    scene->SetOutlines(OutlinesAction->isChecked());
    // (Patterns without mipmaps: on software OpenGL they cost twice the
    // rest of the picture, and the view is made again after every stroke.)
    scene->MipmapsOff();
    scene->Populate(Renderer);
    // (The view the user turned to stays, until another view is picked.)
    if (CameraPlaced && ShownView == ViewPicker->currentIndex())
      camera->DeepCopy(kept);
    CameraPlaced = true;
    ShownView = ViewPicker->currentIndex();
  }
  RenderWindow->Render();
}

void SectionWindow::openDocument(const std::string& path)
{
  SectionDocument document = readSectionDocument(path);
  if (const std::optional<SectionDocument> saved = recoverAutosave(path, document))
  {
    document = *saved;
    Status->setText(tr("Recovered the unsaved sketch of %1").arg(QString::fromStdString(path)));
  }
  Canvas->setSection(document.section);
  Path = path;
  AutosaveKey = path;
  CameraPlaced = false;
  request("reset", Q_ARG(geosketch::SectionDocument, document));
}

Box2 SectionWindow::sketchBox() const
{
  return Box2{ 0, 0, State.document->section.width, State.document->section.height };
}

void SectionWindow::showBackground(const QImage& image, const Box2& extent)
{
  Canvas->setBackground(image, extent);
}

void SectionWindow::saveTo(const std::string& path) const
{
  if (!State.document)
    throw std::runtime_error("there is no sketch yet");
  writeSectionDocument(*State.document, path);
}

void SectionWindow::exportModel(const std::string& path) const
{
  if (!State.block)
    throw std::runtime_error("there is no block yet");
  // (GOCAD TSurf: a TSURF per layer block, as `geosketch build` writes a
  // map's rocks; the others as `geosketch section` writes them.)
  if (cli::extensionOf(path) == ".ts")
    cli::writeRockSolids(vtkMultiBlockDataSet::SafeDownCast(State.block->GetBlock(0)), path);
  else
    cli::writeSectionModel(State.block, path);
}
}
