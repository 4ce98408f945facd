// `geosketch section SECTION.json -o MODEL.vtm|MODEL.gltf|MODEL.obj [--png OUT.png]
// [--size WxH] [--view front|iso]`, `--report` and `--query` (cli.md "Section
// command"): the layer-cake model of a section sketch (vtkLayerCakeSource),
// its strokes' outcomes, the layer at points, files and a picture.
#include "CommandLine.h"
#include "OutputFiles.h"
#include "SectionModelFiles.h"

#include "DocumentError.h"
#include "SectionDocument.h"

#include "vtkLayerCakeScene.h"
#include "vtkLayerCakeSource.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>

namespace geosketch::cli
{
namespace
{
std::string report(vtkLayerCakeSource* source)
{
  using nlohmann::json;
  json strokes = json::array(), layers = json::array();
  for (int i = 0; i < source->GetNumberOfStrokes(); ++i)
  {
    json s = { { "index", i }, { "op", source->GetStrokeOperation(i) }, { "accepted", source->GetStrokeAccepted(i) } };
    if (!source->GetStrokeAccepted(i))
    {
      s["rule"] = source->GetStrokeRule(i);
      s["message"] = source->GetStrokeMessage(i);
    }
    strokes.push_back(s);
  }
  for (int k = 0; k < source->GetNumberOfLayers(); ++k)
    layers.push_back({ { "index", k }, { "blocks", source->GetNumberOfBlocks(k) } });
  return json({ { "strokes", strokes }, { "layers", layers } }).dump(1);
}
}

void addSectionCommand(CLI::App& app, std::function<int()>& run)
{
  struct Options
  {
    std::string input, output, png, size = "1200x900", view = "iso";
    bool report = false, query = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("section",
    "The layer-cake model of a section sketch (geosketch-section/1): layer blocks extruded from the section, "
    "textured with their rock patterns. Writes the model (-o .vtm, .gltf or .obj with .mtl and pattern PNGs), "
    "a picture (--png), the strokes' report (--report, JSON on stdout) or the layer at points (--query: "
    "\"x y\" per line on stdin, the layer index or \"-\" per line on stdout). --png needs an X display "
    "(run it under xvfb-run without one).");
  cmd->add_option("SECTION.json", o->input, "a geosketch-section/1 document")->required();
  cmd->add_option("-o,--output", o->output, "MODEL.vtm, MODEL.gltf or MODEL.obj");
  cmd->add_option("--png", o->png, "a picture of the model");
  cmd->add_option("--size", o->size, "the picture's size in pixels, WxH (default 1200x900)");
  cmd->add_option("--view", o->view, "front (the section as sketched) or iso (default)")
    ->check(CLI::IsMember({ "front", "iso" }));
  cmd->add_flag("--report", o->report, "the strokes' outcomes and the layers' blocks, as JSON on stdout");
  cmd->add_flag("--query", o->query, "\"x y\" per line on stdin, the layer at each point on stdout");
  cmd->callback(
    [o, &run]()
    {
      run = [o]() -> int
      {
        if (o->output.empty() && o->png.empty() && !o->report && !o->query)
          throw DocumentError(o->input, "", "nothing to do: give -o, --png, --report or --query");
        if (!o->output.empty())
        {
          const std::string ext = extensionOf(o->output);
          if (ext != ".vtm" && ext != ".gltf" && ext != ".obj")
            throw DocumentError(o->output, "", "the output must end in .vtm, .gltf or .obj");
        }
        if (!o->png.empty() && extensionOf(o->png) != ".png")
          throw DocumentError(o->png, "", "the picture must end in .png");
        const std::array<int, 2> size = parseWindowSize(o->size);
        // The document first: its errors name the file and the place.
        std::vector<std::string> warnings;
        readSectionDocument(o->input, &warnings);
        printWarnings(warnings);

        // A picture needs an X display (VTK's offscreen windows on Debian are X windows).
        if (!o->png.empty())
        {
          const char* display = std::getenv("DISPLAY");
          if (!display || !*display)
          {
            std::cerr << "error: section --png needs an X display (DISPLAY is not set); run it under xvfb-run\n";
            return NothingBuilt;
          }
        }

        vtkNew<vtkLayerCakeSource> source;
        source->SetFileName(o->input.c_str());
        source->Update();
        if (*source->GetLastError())
          throw std::runtime_error(source->GetLastError());
        for (int i = 0; i < source->GetNumberOfStrokes(); ++i)
          if (!source->GetStrokeAccepted(i))
            std::cerr << "warning: " << o->input << ": stroke " << i << " (" << source->GetStrokeOperation(i)
                      << ") rejected: " << source->GetStrokeRule(i) << ": " << source->GetStrokeMessage(i) << "\n";

        if (o->report)
          std::cout << report(source) << "\n";
        if (o->query)
          for (const std::vector<double>& p : readNumberRows(std::cin, "stdin", 2, "\"x y\""))
          {
            const int layer = source->LayerAt(p[0], p[1]);
            if (layer < 0)
              std::cout << "-\n";
            else
              std::cout << layer << "\n";
          }
        vtkMultiBlockDataSet* model = source->GetOutput();
        if (!o->output.empty())
          writeSectionModel(model, o->output);
        if (!o->png.empty())
        {
          vtkNew<vtkLayerCakeScene> scene;
          scene->SetModel(model);
          scene->SetView(o->view == "front" ? vtkLayerCakeScene::Front : vtkLayerCakeScene::Iso);
          vtkNew<vtkRenderer> renderer;
          vtkNew<vtkRenderWindow> window;
          window->SetOffScreenRendering(1);
          window->SetMultiSamples(0);
          window->SetAlphaBitPlanes(1);
          window->AddRenderer(renderer);
          window->SetSize(size[0], size[1]);
          scene->Populate(renderer);
          window->Render();
          writeWindowPng(window, o->png);
        }
        return Done;
      };
    });
}
}
