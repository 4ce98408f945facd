#include "ViewWindow.h"

#include "OutputFiles.h"

#include "DocumentError.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkCutBlockScene.h"
#include "vtkGeologicBlockScene.h"
#include "vtkImplicitPlaneRepresentation.h"
#include "vtkImplicitPlaneWidget2.h"
#include "vtkInteractorEventRecorder.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkProperty.h"
#include "vtkProperty2D.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSliderRepresentation2D.h"
#include "vtkSliderWidget.h"
#include "vtkSmartPointer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace geosketch::cli
{
namespace
{
vtkSmartPointer<vtkSliderWidget> makeSlider(
  vtkRenderWindowInteractor* interactor, const char* title, double low, double high, double value, double y)
{
  vtkNew<vtkSliderRepresentation2D> slider;
  slider->SetMinimumValue(low);
  slider->SetMaximumValue(high);
  slider->SetValue(value);
  slider->SetTitleText(title);
  slider->GetPoint1Coordinate()->SetCoordinateSystemToNormalizedDisplay();
  slider->GetPoint1Coordinate()->SetValue(0.04, y);
  slider->GetPoint2Coordinate()->SetCoordinateSystemToNormalizedDisplay();
  slider->GetPoint2Coordinate()->SetValue(0.30, y);
  slider->SetSliderLength(0.02);
  slider->SetSliderWidth(0.03);
  slider->SetTubeWidth(0.005);
  slider->SetTitleHeight(0.025);
  slider->SetLabelHeight(0.02);
  for (vtkTextProperty* text : { slider->GetTitleProperty(), slider->GetLabelProperty() })
  {
    text->SetColor(0.1, 0.1, 0.1);
    text->ShadowOff();
    text->BoldOff();
  }
  slider->GetSliderProperty()->SetColor(0.8, 0.3, 0.1);
  slider->GetTubeProperty()->SetColor(0.4, 0.4, 0.4);
  slider->GetCapProperty()->SetColor(0.4, 0.4, 0.4);
  auto widget = vtkSmartPointer<vtkSliderWidget>::New();
  widget->SetInteractor(interactor);
  widget->SetRepresentation(slider);
  widget->SetAnimationModeToJump();
  return widget;
}

double sliderValue(vtkObject* caller)
{
  auto* widget = static_cast<vtkSliderWidget*>(caller);
  return static_cast<vtkSliderRepresentation*>(widget->GetRepresentation())->GetValue();
}

nlohmann::json triple(const double v[3])
{
  return nlohmann::json::array({ v[0], v[1], v[2] });
}
}

struct ViewWindow::Parts
{
  vtkNew<vtkCutBlockScene> scene;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkTextActor> help;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  vtkNew<vtkImplicitPlaneRepresentation> plane;
  vtkNew<vtkImplicitPlaneWidget2> planeWidget;
  vtkSmartPointer<vtkSliderWidget> gap, zscale;
  vtkNew<vtkCallbackCommand> onPlane, onGap, onZScale, onKey;
  vtkSmartPointer<vtkInteractorEventRecorder> recorder;
  std::string recordPath, recordTemporary;

  /// Re-fits the plane widget to the scene's bounds (after the gap or the
  /// z scale changed), keeping its plane.
  void fitPlaneWidget()
  {
    double bounds[6], origin[3], normal[3];
    this->scene->GetBounds(bounds);
    this->plane->GetOrigin(origin);
    this->plane->GetNormal(normal);
    this->plane->PlaceWidget(bounds);
    this->plane->SetOrigin(origin);
    this->plane->SetNormal(normal);
  }
};

ViewWindow::ViewWindow(vtkMultiBlockDataSet* solids, double zscale, const std::string& title)
  : parts(std::make_unique<Parts>())
{
  Parts& p = *this->parts;
  p.scene->SetSolids(solids);
  p.scene->SetZScale(zscale);
  double bounds[6];
  p.scene->GetBounds(bounds);
  // The first cut: the vertical plane through the middle, the southern half
  // removed, so the iso view looks at the section.
  double origin[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]) };
  double normal[3] = { 0, -1, 0 };
  p.scene->SetCutPlane(origin, normal);
  p.scene->SetCutEnabled(true);

  p.scene->Populate(p.renderer);
  p.help->SetInput("drag the plane to cut (arrow: removed side)   c: cut on/off   sliders: gap, z scale");
  p.help->GetTextProperty()->SetColor(0.2, 0.2, 0.2);
  p.help->GetTextProperty()->SetFontSize(13);
  p.help->SetDisplayPosition(10, 10);
  p.renderer->AddViewProp(p.help);

  p.window->AddRenderer(p.renderer);
  p.window->SetSize(Width, Height);
  p.window->SetWindowName(title.c_str());
  p.interactor->SetRenderWindow(p.window);
  p.interactor->SetInteractorStyle(p.style);

  p.plane->SetPlaceFactor(1.0);
  p.plane->PlaceWidget(bounds);
  p.plane->SetOrigin(origin);
  p.plane->SetNormal(normal);
  p.plane->OutlineTranslationOff();
  p.plane->ScaleEnabledOff();
  p.plane->SetDrawOutline(true);
  p.plane->GetPlaneProperty()->SetOpacity(0.15);
  p.plane->GetSelectedPlaneProperty()->SetOpacity(0.25);
  p.planeWidget->SetInteractor(p.interactor);
  p.planeWidget->SetRepresentation(p.plane);

  p.onPlane->SetClientData(&p);
  p.onPlane->SetCallback(
    [](vtkObject*, unsigned long, void* client, void*)
    {
      auto& s = *static_cast<Parts*>(client);
      s.scene->SetCutPlane(s.plane->GetOrigin(), s.plane->GetNormal());
    });
  p.planeWidget->AddObserver(vtkCommand::InteractionEvent, p.onPlane);

  const double height = bounds[5] - bounds[4];
  p.gap = makeSlider(p.interactor, "gap", 0.0, 0.25 * height, 0.0, 0.10);
  p.onGap->SetClientData(&p);
  p.onGap->SetCallback(
    [](vtkObject* caller, unsigned long, void* client, void*)
    {
      auto& s = *static_cast<Parts*>(client);
      s.scene->SetGap(sliderValue(caller));
      s.fitPlaneWidget();
    });
  p.gap->AddObserver(vtkCommand::InteractionEvent, p.onGap);

  p.zscale = makeSlider(
    p.interactor, "z scale", 0.5 * std::min(zscale, 1.0), 5.0 * std::max(zscale, 1.0), zscale, 0.22);
  p.onZScale->SetClientData(&p);
  p.onZScale->SetCallback(
    [](vtkObject* caller, unsigned long, void* client, void*)
    {
      auto& s = *static_cast<Parts*>(client);
      s.scene->SetZScale(sliderValue(caller));
      s.fitPlaneWidget();
    });
  p.zscale->AddObserver(vtkCommand::InteractionEvent, p.onZScale);

  p.onKey->SetClientData(&p);
  p.onKey->SetCallback(
    [](vtkObject* caller, unsigned long, void* client, void*)
    {
      auto& s = *static_cast<Parts*>(client);
      auto* keys = static_cast<vtkRenderWindowInteractor*>(caller);
      if (keys->GetKeyCode() != 'c')
        return;
      const bool on = !s.scene->GetCutEnabled();
      s.scene->SetCutEnabled(on);
      s.planeWidget->SetEnabled(on);
      s.window->Render();
    });
  p.interactor->AddObserver(vtkCommand::KeyPressEvent, p.onKey);

  p.interactor->Initialize();
  p.planeWidget->On();
  p.gap->On();
  p.zscale->On();
  p.window->Render();
}

ViewWindow::~ViewWindow()
{
  Parts& p = *this->parts;
  if (p.recorder)
  {
    p.recorder->Off();
    p.recorder = nullptr;
    std::remove(p.recordTemporary.c_str());
  }
}

void ViewWindow::record(const std::string& path)
{
  Parts& p = *this->parts;
  p.recordPath = path;
  p.recordTemporary = path + ".tmp-" + std::to_string(getpid());
  if (!std::ofstream(p.recordTemporary))
    throw DocumentError(path, "", "cannot be written");
  p.recorder = vtkSmartPointer<vtkInteractorEventRecorder>::New();
  p.recorder->SetInteractor(p.interactor);
  p.recorder->KeyPressActivationOff(); // key i is not the recorder's switch here
  p.recorder->SetFileName(p.recordTemporary.c_str());
  p.recorder->On();
  p.recorder->Record();
}

void ViewWindow::play(const std::string& path)
{
  checkEventFile(path);
  Parts& p = *this->parts;
  vtkNew<vtkInteractorEventRecorder> player;
  player->SetInteractor(p.interactor);
  player->KeyPressActivationOff();
  player->SetFileName(path.c_str());
  player->On();
  player->Play();
  player->Off();
  player->SetInteractor(nullptr);
  p.window->Render();
}

void ViewWindow::run()
{
  Parts& p = *this->parts;
  p.interactor->Start();
  if (p.recorder)
  {
    // The recorder closes its file when it goes; then the file is renamed.
    p.recorder->Off();
    p.recorder->SetInteractor(nullptr);
    p.recorder = nullptr;
    std::filesystem::rename(p.recordTemporary, p.recordPath);
  }
}

void ViewWindow::writePng(const std::string& path)
{
  this->parts->window->Render();
  writeWindowPng(this->parts->window, path);
}

std::string ViewWindow::state() const
{
  Parts& p = *this->parts;
  double origin[3], normal[3];
  p.scene->GetCutPlane(origin, normal);
  vtkCamera* camera = p.renderer->GetActiveCamera();
  nlohmann::json s;
  s["cut"] = { { "enabled", p.scene->GetCutEnabled() }, { "origin", triple(origin) }, { "normal", triple(normal) } };
  s["gap"] = p.scene->GetGap();
  s["zscale"] = p.scene->GetZScale();
  s["camera"] = { { "position", triple(camera->GetPosition()) }, { "focal_point", triple(camera->GetFocalPoint()) },
    { "view_up", triple(camera->GetViewUp()) }, { "view_angle", camera->GetViewAngle() } };
  const int* size = p.window->GetSize();
  s["size"] = { size[0], size[1] };
  return s.dump();
}

void checkEventFile(const std::string& path)
{
  std::ifstream in(path);
  if (!in || std::filesystem::is_directory(path))
    throw DocumentError(path, "", "cannot be opened");
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line))
  {
    ++number;
    std::istringstream fields(line);
    std::string event;
    if (!(fields >> event) || event[0] == '#')
      continue;
    int x, y;
    if (vtkCommand::GetEventIdFromString(event.c_str()) == vtkCommand::NoEvent || !(fields >> x >> y))
      throw DocumentError(path, "",
        "line " + std::to_string(number) +
          ": expected an interaction event \"EventName X Y ...\" (as vtkInteractorEventRecorder writes), found \"" +
          line + "\"");
  }
  if (in.bad())
    throw DocumentError(path, "", "cannot be read");
}
}
