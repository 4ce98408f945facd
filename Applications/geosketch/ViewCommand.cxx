// `geosketch view MAP.json|MODEL.vtm [--resolution NXxNYxNZ] [--zscale S]`:
// the block model in an interactive window (vtkCutBlockScene) with a
// cut-plane widget (capped sections in the rocks' colours), a slider for the
// exploded view's gap and a slider for the vertical exaggeration; key `c`
// turns the cut on and off. Needs an X display (exit 1 without one).
#include "CommandLine.h"
#include "MapModel.h"

#include "DocumentError.h"
#include "MapDocumentIO.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCutBlockScene.h"
#include "vtkImplicitPlaneRepresentation.h"
#include "vtkImplicitPlaneWidget2.h"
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

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

namespace geosketch::cli
{
namespace
{
/// What the widgets' callbacks act on.
struct ViewState
{
  vtkCutBlockScene* scene = nullptr;
  vtkImplicitPlaneWidget2* planeWidget = nullptr;
  vtkImplicitPlaneRepresentation* plane = nullptr;
  vtkRenderWindow* window = nullptr;
};

/// Re-fits the plane widget to the scene's bounds (after the gap or the
/// z scale changed), keeping its plane.
void fitPlaneWidget(ViewState& s)
{
  double bounds[6], origin[3], normal[3];
  s.scene->GetBounds(bounds);
  s.plane->GetOrigin(origin);
  s.plane->GetNormal(normal);
  s.plane->PlaceWidget(bounds);
  s.plane->SetOrigin(origin);
  s.plane->SetNormal(normal);
}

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
}

void addViewCommand(CLI::App& app, std::function<int()>& run)
{
  struct Options
  {
    std::string input, resolution = "100x100x36";
    double zscale = 1.0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("view",
    "Show the block model of a map (or of a MODEL.vtm written by build) in an interactive window: drag the "
    "cut plane (arrow: normal, toward the removed part) to see capped sections in the rocks' colours; the "
    "sliders set the exploded view's gap and the vertical exaggeration; key c turns the cut on and off. Needs "
    "an X display.");
  cmd->add_option("INPUT", o->input, "MAP.json or MODEL.vtm")->required();
  cmd->add_option("--zscale", o->zscale, "initial vertical exaggeration (default 1)")->check(CLI::Range(0.01, 100.0));
  cmd->add_option("--resolution", o->resolution, "grid points across the model box for a map (default 100x100x36)");
  cmd->callback(
    [o, &run]()
    {
      run = [o]()
      {
        const std::array<int, 3> grid = parseResolution(o->resolution);
        // An unusable input is exit 2 with or without a display.
        const bool vtm = o->input.size() >= 4 && o->input.compare(o->input.size() - 4, 4, ".vtm") == 0;
        if (vtm)
        {
          if (!std::filesystem::is_regular_file(o->input))
            throw DocumentError(o->input, "", "cannot be opened");
        }
        else
          readMapDocument(o->input);
        const char* display = std::getenv("DISPLAY");
        if (!display || !*display)
        {
          std::cerr << "error: view needs an X display (DISPLAY is not set)\n";
          return NothingBuilt;
        }
        std::string colors;
        vtkSmartPointer<vtkMultiBlockDataSet> solids = loadRockSolids(o->input, grid, &colors);
        if (!solids)
          return NothingBuilt;

        vtkNew<vtkCutBlockScene> scene;
        scene->SetSolids(solids);
        if (!colors.empty())
          scene->SetColorsFromMap(colors.c_str());
        scene->SetZScale(o->zscale);
        double bounds[6];
        scene->GetBounds(bounds);
        // The first cut: the vertical plane through the middle, the southern
        // half removed, so the iso view looks at the section.
        const double origin[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
          0.5 * (bounds[4] + bounds[5]) };
        const double normal[3] = { 0, -1, 0 };
        scene->SetCutPlane(origin, normal);
        scene->SetCutEnabled(true);

        vtkNew<vtkRenderer> renderer;
        scene->Populate(renderer);
        vtkNew<vtkTextActor> help;
        help->SetInput("drag the plane to cut (arrow: removed side)   c: cut on/off   sliders: gap, z scale");
        help->GetTextProperty()->SetColor(0.2, 0.2, 0.2);
        help->GetTextProperty()->SetFontSize(13);
        help->SetDisplayPosition(10, 10);
        renderer->AddViewProp(help);

        vtkNew<vtkRenderWindow> window;
        window->AddRenderer(renderer);
        window->SetSize(1200, 900);
        window->SetWindowName(("geosketch view " + o->input).c_str());
        vtkNew<vtkRenderWindowInteractor> interactor;
        interactor->SetRenderWindow(window);
        vtkNew<vtkInteractorStyleTrackballCamera> style;
        interactor->SetInteractorStyle(style);

        vtkNew<vtkImplicitPlaneRepresentation> plane;
        plane->SetPlaceFactor(1.0);
        plane->PlaceWidget(bounds);
        plane->SetOrigin(const_cast<double*>(origin));
        plane->SetNormal(const_cast<double*>(normal));
        plane->OutlineTranslationOff();
        plane->ScaleEnabledOff();
        plane->SetDrawOutline(true);
        plane->GetPlaneProperty()->SetOpacity(0.15);
        plane->GetSelectedPlaneProperty()->SetOpacity(0.25);
        vtkNew<vtkImplicitPlaneWidget2> planeWidget;
        planeWidget->SetInteractor(interactor);
        planeWidget->SetRepresentation(plane);

        ViewState state{ scene, planeWidget, plane, window };
        vtkNew<vtkCallbackCommand> onPlane;
        onPlane->SetClientData(&state);
        onPlane->SetCallback(
          [](vtkObject*, unsigned long, void* client, void*)
          {
            auto& s = *static_cast<ViewState*>(client);
            s.scene->SetCutPlane(s.plane->GetOrigin(), s.plane->GetNormal());
          });
        planeWidget->AddObserver(vtkCommand::InteractionEvent, onPlane);

        const double height = bounds[5] - bounds[4];
        vtkSmartPointer<vtkSliderWidget> gap = makeSlider(interactor, "gap", 0.0, 0.25 * height, 0.0, 0.10);
        vtkNew<vtkCallbackCommand> onGap;
        onGap->SetClientData(&state);
        onGap->SetCallback(
          [](vtkObject* caller, unsigned long, void* client, void*)
          {
            auto& s = *static_cast<ViewState*>(client);
            s.scene->SetGap(sliderValue(caller));
            fitPlaneWidget(s);
          });
        gap->AddObserver(vtkCommand::InteractionEvent, onGap);

        vtkSmartPointer<vtkSliderWidget> zscale = makeSlider(
          interactor, "z scale", 0.5 * std::min(o->zscale, 1.0), 5.0 * std::max(o->zscale, 1.0), o->zscale, 0.22);
        vtkNew<vtkCallbackCommand> onZScale;
        onZScale->SetClientData(&state);
        onZScale->SetCallback(
          [](vtkObject* caller, unsigned long, void* client, void*)
          {
            auto& s = *static_cast<ViewState*>(client);
            s.scene->SetZScale(sliderValue(caller));
            fitPlaneWidget(s);
          });
        zscale->AddObserver(vtkCommand::InteractionEvent, onZScale);

        vtkNew<vtkCallbackCommand> onKey;
        onKey->SetClientData(&state);
        onKey->SetCallback(
          [](vtkObject* caller, unsigned long, void* client, void*)
          {
            auto& s = *static_cast<ViewState*>(client);
            auto* keys = static_cast<vtkRenderWindowInteractor*>(caller);
            if (keys->GetKeyCode() != 'c')
              return;
            const bool on = !s.scene->GetCutEnabled();
            s.scene->SetCutEnabled(on);
            s.planeWidget->SetEnabled(on);
            s.window->Render();
          });
        interactor->AddObserver(vtkCommand::KeyPressEvent, onKey);

        interactor->Initialize();
        planeWidget->On();
        gap->On();
        zscale->On();
        window->Render();
        std::cerr << "view: window open; close it (or press q) to quit\n";
        interactor->Start();
        return Done;
      };
    });
}
}
