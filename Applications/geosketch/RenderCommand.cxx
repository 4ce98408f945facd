// `geosketch render MAP.json|MODEL.vtm --png OUT.png [--size WxH]
// [--view iso|top|north|south|east|west] [--exploded GAP] [--zscale S]
// [--cut x0,y0,x1,y1[,x2,y2...]] [--resolution NXxNYxNZ]` (cli.md): the block
// model as a picture, written to a temporary name and renamed. A cut (from
// --cut, else the document's last `cut` stroke) removes the part on the right
// of the line's drawing direction; each rock shows its section in its colour.
#include "CommandLine.h"
#include "OutputFiles.h"
#include "MapModel.h"

#include "DocumentError.h"
#include "MapDocumentIO.h"

#include "PolylineCut.h"

#include "vtkExplodeRocks.h"
#include "vtkGeologicBlockScene.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolylineCutFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <regex>
#include <unistd.h>

namespace geosketch::cli
{
namespace
{
/// "x0,y0,x1,y1[,...]": at least two distinct points.
Polyline2 parseCutLine(const std::string& text)
{
  std::vector<double> numbers;
  std::size_t start = 0;
  while (start <= text.size())
  {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v))
      throw DocumentError("--cut", "", "expected x0,y0,x1,y1[,x2,y2...] (numbers), found \"" + text + "\"");
    numbers.push_back(v);
    start = comma + 1;
  }
  if (numbers.size() < 4 || numbers.size() % 2 != 0)
    throw DocumentError("--cut", "", "expected pairs of coordinates x0,y0,x1,y1[,...] (at least two points), found \"" + text + "\"");
  Polyline2 line;
  for (std::size_t k = 0; k < numbers.size(); k += 2)
    line.emplace_back(numbers[k], numbers[k + 1]);
  try
  {
    PolylineCut check(line);
  }
  catch (const std::invalid_argument&)
  {
    throw DocumentError("--cut", "", "the cutting line needs at least two distinct points, found \"" + text + "\"");
  }
  return line;
}

bool endsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
}

void addRenderCommand(CLI::App& app, std::function<int()>& run)
{
  struct Options
  {
    std::string input, png, size = "1200x900", view = "iso", resolution = "100x100x36", cut;
    double zscale = 1.0;
    double exploded = 0.0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("render",
    "Render the block model of a map (or of a MODEL.vtm written by build) to a PNG picture, in rock "
    "colours with a legend in age order. Needs an X display (run under xvfb-run without one).");
  cmd->add_option("INPUT", o->input, "MAP.json or MODEL.vtm")->required();
  cmd->add_option("--png", o->png, "the picture to write")->required();
  cmd->add_option("--size", o->size, "WxH in pixels (default 1200x900)");
  cmd->add_option("--view", o->view, "iso, top, north, south, east or west (default iso)")
    ->check(CLI::IsMember({ "iso", "top", "north", "south", "east", "west" }));
  cmd->add_option("--zscale", o->zscale, "vertical exaggeration (default 1)")->check(CLI::Range(0.01, 100.0));
  cmd->add_option("--exploded", o->exploded, "pull the rocks apart in age order by GAP map units (default 0)")
    ->check(CLI::Range(0.0, 1e9));
  cmd->add_option("--cut", o->cut,
    "cut the model along the vertical surface through the polyline x0,y0,x1,y1[,...] (map coordinates) and "
    "remove the part on its right (of the drawing direction); without it, the map's last cut stroke cuts");
  cmd->add_option("--resolution", o->resolution, "grid points across the model box for a map (default 100x100x36)");
  cmd->callback(
    [o, &run]()
    {
      run = [o]()
      {
        // Everything about the input is checked before the display is looked
        // for: an unusable input is exit 2 with or without a display.
        if (!endsWith(o->png, ".png"))
          throw DocumentError(o->png, "", "the picture must end in .png");
        const std::array<int, 2> size = parseWindowSize(o->size);
        const std::array<int, 3> grid = parseResolution(o->resolution);
        std::optional<Polyline2> cutLine;
        if (!o->cut.empty())
          cutLine = parseCutLine(o->cut);
        vtkSmartPointer<vtkMultiBlockDataSet> solids;
        const bool vtm = endsWith(o->input, ".vtm");
        if (vtm)
        {
          if (cutLine)
            throw DocumentError("--cut", "", "cutting needs the map (MAP.json): a MODEL.vtm holds only the surfaces");
          solids = readRockSolidsFile(o->input);
        }
        // The map, read once (an unusable one is an input error before the
        // display is looked for); its cut stroke, when there is one and no
        // --cut: a bad one is an input error too (named by its stroke).
        std::optional<MapDocument> document;
        std::vector<std::string> warnings;
        if (!vtm)
        {
          document = readMapDocument(o->input, &warnings);
          if (!cutLine)
            if (const auto fromDocument = documentCut(*document, o->input))
              cutLine = fromDocument->points();
        }
        const char* display = std::getenv("DISPLAY");
        if (!display || !*display)
        {
          std::cerr << "error: render needs an X display (DISPLAY is not set); run it under xvfb-run\n";
          return NothingBuilt;
        }
        if (!vtm)
        {
          MapModel m = loadMapModel(o->input, std::move(*document), warnings);
          if (!m.anythingBuilt())
          {
            std::cerr << "error: " << o->input << ": no series of the map could be modelled\n";
            return NothingBuilt;
          }
          vtkNew<vtkPolylineCutFunction> cut;
          if (cutLine)
          {
            vtkNew<vtkPoints> points;
            for (const auto& p : *cutLine)
              points->InsertNextPoint(p.x(), p.y(), 0.0);
            cut->SetPoints(points);
          }
          solids = meshRockSolids(m, grid, o->input, cutLine ? cut.Get() : nullptr);
        }
        vtkNew<vtkGeologicBlockScene> scene;
        if (o->exploded > 0)
        {
          vtkNew<vtkExplodeRocks> explode;
          explode->SetInputData(solids);
          explode->SetGap(o->exploded);
          explode->SetZScale(o->zscale);
          explode->Update();
          solids = explode->GetOutput();
        }
        else
          scene->SetZScale(o->zscale);
        scene->SetSolids(solids);
        const std::vector<std::string> views = { "iso", "top", "north", "south", "east", "west" };
        scene->SetView(static_cast<int>(std::find(views.begin(), views.end(), o->view) - views.begin()));
        vtkNew<vtkRenderer> renderer;
        scene->Populate(renderer);
        vtkNew<vtkRenderWindow> window;
        window->SetOffScreenRendering(1);
        window->AddRenderer(renderer);
        window->SetSize(size[0], size[1]);
        window->Render();
        writeWindowPng(window, o->png);
        return Done;
      };
    });
}
}
