// The map pipeline connected by ports in C++, as the Python example does:
// strokes (polydata edited in place) -> vtkContactGraphFilter ->
// vtkGeologicModelFilter -> vtkSeriesCSG -> vtkClipRocksWithPlane ->
// mapper (each rock's cell colours) -> picture. Fig. 14 without its last
// contact first; then the contact appended to the strokes' polydata:
// - exactly the stages downstream of what changed run again (a change of
//   the cut plane runs the cut alone; the strokes, every stage once);
// - each keeps what its input did not change (the graph inserts one
//   stroke; one series is solved again);
// - the solids equal those of a pipeline fed the whole document at once;
// - the picture shows the new rock (Chalk) in its colour, and matches the
//   baseline.
#include "MapPipeline.h"
#include "TestArguments.h"

#include "MapDocumentIO.h"
#include "StrokePolyData.h"
#include "vtkClipRocksWithPlane.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkCellData.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkStringArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <iostream>
#include <map>

namespace
{
int check(bool ok, const std::string& what)
{
  if (!ok)
    std::cerr << "FAILED: " << what << "\n";
  return ok ? 0 : 1;
}

/// How many times each stage ran (its StartEvent).
struct Runs
{
  std::map<vtkObject*, int> count;
  void watch(vtkAlgorithm* a)
  {
    vtkNew<vtkCallbackCommand> cb;
    cb->SetClientData(this);
    cb->SetCallback([](vtkObject* caller, unsigned long, void* self, void*) { ++static_cast<Runs*>(self)->count[caller]; });
    a->AddObserver(vtkCommand::StartEvent, cb);
  }
  int of(vtkAlgorithm* a) { return count[a]; }
  void reset() { count.clear(); }
};

/// Pixels of the picture near `rgb` (0..255) lit from 55% to 100%.
int pixelsOf(vtkRenderWindow* window, const double rgb[3])
{
  vtkNew<vtkWindowToImageFilter> shot;
  shot->SetInput(window);
  shot->ReadFrontBufferOff();
  shot->Update();
  vtkDataArray* pixels = shot->GetOutput()->GetPointData()->GetScalars();
  int count = 0;
  for (vtkIdType i = 0; i < pixels->GetNumberOfTuples(); ++i)
  {
    double p[4];
    pixels->GetTuple(i, p);
    // The same hue: each channel the colour's scaled by one factor.
    const double f = (p[0] + p[1] + p[2]) / (rgb[0] + rgb[1] + rgb[2]);
    bool near = f > 0.55 && f < 1.05;
    for (int c = 0; c < 3 && near; ++c)
      near = std::abs(p[c] - f * rgb[c]) < 8;
    count += near;
  }
  return count;
}
}

int TestMapPipeline(int argc, char* argv[])
{
  const TestArguments args(argc, argv);
  int failures = 0;
  const std::string file = args.data + "/maps/fig14-complex.json";
  const geosketch::MapDocument whole = geosketch::readMapDocument(file);
  geosketch::MapDocument start = whole;
  const geosketch::Stroke chalk = start.strokes[9]; // the last contact
  start.strokes.erase(start.strokes.begin() + 9);
  vtkNew<vtkPolyData> strokes;
  geosketch::mapDocumentToPolyData(start, strokes);

  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(strokes);
  vtkNew<vtkContactGraphFilter> contacts;
  contacts->SetInputConnection(producer->GetOutputPort());
  vtkNew<vtkGeologicModelFilter> model;
  model->SetInputConnection(contacts->GetOutputPort(0));
  model->SetResolution(60, 60, 24);
  vtkNew<vtkSeriesCSG> solids;
  solids->SetInputConnection(model->GetOutputPort());
  vtkNew<vtkClipRocksWithPlane> cut;
  cut->SetInputConnection(solids->GetOutputPort());
  cut->SetOrigin(500, 500, -200);
  cut->SetNormal(-1, -0.6, 0);
  cut->GlobalWarningDisplayOff(); // (caps through grid nodes on the plane fall back to vtkClipClosedSurface)
  vtkNew<vtkCompositePolyDataMapper2> mapper;
  mapper->SetInputConnection(cut->GetOutputPort());
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray("color");
  mapper->SetColorModeToDirectScalars();
  Runs runs;
  for (vtkAlgorithm* a : std::initializer_list<vtkAlgorithm*>{ contacts, model, solids, cut })
    runs.watch(a);

  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->BackfaceCullingOn();
  actor->GetProperty()->SetAmbient(0.3);
  actor->GetProperty()->SetDiffuse(0.8);
  actor->SetScale(1, 1, 1.5);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1, 1, 1);
  vtkNew<vtkRenderWindow> window;
  window->AddRenderer(renderer);
  window->SetSize(640, 480);
  window->SetMultiSamples(0);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(-1.0, -1.4, 1.1);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  window->Render();
  renderer->ResetCamera();
  window->Render();
  failures += check(runs.of(contacts) == 1 && runs.of(model) == 1 && runs.of(solids) == 1 && runs.of(cut) == 1,
    "every stage ran once");
  failures += check(solids->GetOutput()->GetNumberOfBlocks() == 7, "seven rocks before the Chalk");
  const double chalkColor[3] = { 0xf2, 0xef, 0xe2 };
  const int before = pixelsOf(window, chalkColor);

  // The cut plane moved: the cut alone runs again.
  runs.reset();
  cut->SetOrigin(480, 500, -200);
  window->Render();
  failures += check(runs.of(cut) == 1 && runs.of(solids) == 0 && runs.of(model) == 0 && runs.of(contacts) == 0,
    "a new cut runs the cut alone");
  cut->SetOrigin(500, 500, -200);

  // The pen draws the Chalk contact: appended to the strokes in place.
  runs.reset();
  {
    vtkNew<vtkIdList> ids;
    for (const auto& p : chalk.points)
    {
      ids->InsertNextId(strokes->GetPoints()->InsertNextPoint(p.x(), p.y(), whole.map.top));
      strokes->GetPointData()->GetArray("Time")->InsertNextTuple1(std::nan(""));
    }
    strokes->GetLines()->InsertNextCell(ids);
    vtkCellData* cd = strokes->GetCellData();
    vtkStringArray::SafeDownCast(cd->GetAbstractArray("Pen"))->InsertNextValue("contact");
    vtkStringArray::SafeDownCast(cd->GetAbstractArray("Rock"))->InsertNextValue(*chalk.rock);
    vtkStringArray::SafeDownCast(cd->GetAbstractArray("Side"))->InsertNextValue(geosketch::sideName(chalk.side));
    cd->GetArray("Zoom")->InsertNextTuple1(chalk.zoom ? *chalk.zoom : std::nan(""));
    cd->GetArray("Group")->InsertNextTuple1(std::nan(""));
    cd->GetArray("Order")->InsertNextTuple1(9); // its place in drawing order (the cut stroke is 10)
    vtkIntArray::SafeDownCast(cd->GetArray("Order"))->SetValue(9, 10); // the cut stroke moves after it
    strokes->Modified();
  }
  window->Render();
  failures += check(runs.of(contacts) == 1 && runs.of(model) == 1 && runs.of(solids) == 1 && runs.of(cut) == 1,
    "the strokes changed: every stage ran once");
  failures += check(contacts->GetNumberOfContactsInserted() == 1 && contacts->GetNumberOfContactsKept() == 9,
    "the graph inserted the new contact alone");
  failures += check(model->GetNumberOfSeriesSolved() == 1 && model->GetNumberOfSeriesKept() == 1,
    "one series solved again, the other kept");
  failures += check(solids->GetOutput()->GetNumberOfBlocks() == 8, "eight rocks with the Chalk");

  // The same solids as a pipeline fed the whole document.
  MapPipeline fresh(file, 60, 60, 24);
  fresh.solids->Update();
  vtkMultiBlockDataSet* a = solids->GetOutput();
  vtkMultiBlockDataSet* b = fresh.solids->GetOutput();
  bool same = a->GetNumberOfBlocks() == b->GetNumberOfBlocks();
  for (unsigned int k = 0; same && k < a->GetNumberOfBlocks(); ++k)
  {
    auto* x = vtkPolyData::SafeDownCast(a->GetBlock(k));
    auto* y = vtkPolyData::SafeDownCast(b->GetBlock(k));
    same = x && y && x->GetNumberOfPoints() == y->GetNumberOfPoints() && x->GetNumberOfCells() == y->GetNumberOfCells();
    for (vtkIdType p = 0; same && p < x->GetNumberOfPoints(); ++p)
    {
      double u[3], v[3];
      x->GetPoint(p, u);
      y->GetPoint(p, v);
      same = u[0] == v[0] && u[1] == v[1] && u[2] == v[2];
    }
  }
  failures += check(same, "the solids are those of the whole document at once");

  const int after = pixelsOf(window, chalkColor);
  failures += check(after > 1500 && after > 10 * before,
    "the Chalk shows in its colour: " + std::to_string(after) + " pixels, before " + std::to_string(before));
  const int result = vtkRegressionTestImage(window);
  return failures == 0 && result == vtkRegressionTester::PASSED ? 0 : 1;
}
