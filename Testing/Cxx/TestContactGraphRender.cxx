// Image regression test: the regions and contacts of the Fig. 14 map,
// coloured by the legend, unconformities drawn thicker than the other contacts.
#include "TestArguments.h"
#include "vtkContactGraphFilter.h"
#include "vtkStrokeSource.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkThreshold.h"
#include "vtkUnsignedCharArray.h"
#include "vtkGeometryFilter.h"

#include <map>

int TestContactGraphRender(int argc, char* argv[])
{
  const TestArguments args(argc, argv);
  vtkNew<vtkStrokeSource> source;
  source->SetFileName((args.data + "/maps/fig14-complex.json").c_str());
  vtkNew<vtkContactGraphFilter> graph;
  graph->SetInputConnection(source->GetOutputPort());
  graph->Update();

  // Rock colours from the legend.
  vtkFieldData* fd = source->GetOutput()->GetFieldData();
  auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray("LegendRocks"));
  auto* colors = vtkStringArray::SafeDownCast(fd->GetAbstractArray("LegendColors"));
  std::map<std::string, std::string> colorOf;
  for (vtkIdType i = 0; names && colors && i < names->GetNumberOfValues(); ++i)
    colorOf[names->GetValue(i)] = colors->GetValue(i);
  vtkPolyData* regions = graph->GetRegionsOutput();
  auto* rock = vtkStringArray::SafeDownCast(regions->GetCellData()->GetAbstractArray("rock"));
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetNumberOfComponents(3);
  rgb->SetName("rgb");
  for (vtkIdType c = 0; c < regions->GetNumberOfCells(); ++c)
  {
    const std::string hex = colorOf.count(rock->GetValue(c)) ? colorOf[rock->GetValue(c)] : "#808080";
    const unsigned long v = std::stoul(hex.substr(1), nullptr, 16);
    rgb->InsertNextTuple3((v >> 16) & 255, (v >> 8) & 255, v & 255);
  }
  regions->GetCellData()->SetScalars(rgb);

  vtkNew<vtkPolyDataMapper> regionMapper;
  regionMapper->SetInputData(regions);
  regionMapper->SetColorModeToDirectScalars();
  regionMapper->SetScalarModeToUseCellData();
  vtkNew<vtkActor> regionActor;
  regionActor->SetMapper(regionMapper);

  // Contacts: conformable thin, unconformities thick.
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(regionActor);
  for (int unconformity = 0; unconformity < 2; ++unconformity)
  {
    vtkNew<vtkThreshold> pick;
    pick->SetInputData(graph->GetContactsOutput());
    pick->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "unconformity");
    pick->SetLowerThreshold(unconformity - 0.5);
    pick->SetUpperThreshold(unconformity + 0.5);
    pick->SetThresholdFunction(vtkThreshold::THRESHOLD_BETWEEN);
    vtkNew<vtkGeometryFilter> surface;
    surface->SetInputConnection(pick->GetOutputPort());
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(surface->GetOutputPort());
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.1, 0.1, 0.1);
    actor->GetProperty()->SetLineWidth(unconformity ? 5.0f : 2.0f);
    actor->SetPosition(0, 0, 1);
    renderer->AddActor(actor);
  }
  renderer->SetBackground(1, 1, 1);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(500, 500);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.25);
  window->Render();
  const int result = vtkRegressionTestImage(window);
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
