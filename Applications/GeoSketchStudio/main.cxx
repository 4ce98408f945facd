// `geosketch-studio [DOCUMENT.json] [--replay] [--save OUT.json]
// [--screenshot OUT.png] [--quit]` (cli.md): the sketching application on
// a map document (a new 1 km map without one). --replay draws the
// document's strokes into an empty sketch of the same map through the
// canvas (StrokeReplay.h), --save writes the document once the model is up
// to date, --screenshot the whole window, --quit exits afterwards: 0, or 2
// for an unusable document or arguments, 1 when a file cannot be written.
// Every change is autosaved (Autosave.h); opening a document whose sketch
// was not saved brings that sketch back.
#include "Autosave.h"
#include "StrokeReplay.h"
#include "StudioWindow.h"

#include "DocumentError.h"
#include "LargeBuffer.h"
#include "MapDocumentIO.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkSMPTools.h"

#include <QApplication>
#include <QEventLoop>
#include <QSurfaceFormat>
#include <QTimer>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

using namespace geosketch;

namespace
{
constexpr int Done = 0, CannotWrite = 1, Unusable = 2;

int usage(const std::string& problem)
{
  std::cerr << "geosketch-studio: " << problem << "\n"
            << "usage: geosketch-studio [DOCUMENT.json] [--replay] [--save OUT.json] [--screenshot OUT.png] [--quit]\n";
  return Unusable;
}

/// A new map: 1 km square, 400 m deep, its base rock A.
MapDocument newMap()
{
  MapDocument d;
  d.map.bounds = Box2{ 0, 0, 1000, 1000 };
  d.map.top = 0;
  d.map.bottom = -400;
  return d;
}
}

int main(int argc, char** argv)
{
  // (The model is made again after every stroke: the memory freed is kept
  // for the next one, not handed back and faulted in again, LargeBuffer.h.)
  geosketch::keepFreedMemory();
  std::string documentPath, savePath, screenshotPath;
  bool replay = false, quit = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--replay")
      replay = true;
    else if (a == "--quit")
      quit = true;
    else if (a == "--save" || a == "--screenshot")
    {
      if (i + 1 >= argc)
        return usage(a + " needs a file name");
      (a == "--save" ? savePath : screenshotPath) = argv[++i];
    }
    else if (a == "-h" || a == "--help")
    {
      usage("the sketching application");
      return Done;
    }
    else if (!a.empty() && a[0] == '-')
      return usage("unknown option " + a);
    else if (documentPath.empty())
      documentPath = a;
    else
      return usage("more than one document: " + documentPath + " and " + a);
  }
  if (replay && documentPath.empty())
    return usage("--replay needs a document");

  MapDocument document = newMap();
  if (!documentPath.empty())
  {
    try
    {
      std::ifstream in(documentPath);
      std::stringstream text;
      text << in.rdbuf();
      const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
      if (j.is_object() && j.contains("format") && j["format"].is_string() &&
        j["format"].get<std::string>().rfind("geosketch-section/", 0) == 0)
      {
        std::cerr << "error: " << documentPath
                  << ": a section sketch; this version of GeoSketch Studio sketches maps only\n";
        return Unusable;
      }
      std::vector<std::string> warnings;
      document = readMapDocument(documentPath, &warnings);
      for (const std::string& w : warnings)
        std::cerr << "warning: " << w << "\n";
    }
    catch (const DocumentError& e)
    {
      std::cerr << "error: " << e.what() << "\n";
      return Unusable;
    }
  }


  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("GeoSketch Studio");

  const std::vector<Stroke> strokes = document.strokes;
  MapDocument start = document;
  std::string recovered;
  if (replay)
    start.strokes.clear();
  else if (const std::optional<MapDocument> saved = studio::recoverAutosave(documentPath, document))
  {
    // A sketch of this document that was not saved (a crash, a kill): it
    // comes back as it was.
    start = *saved;
    recovered = studio::autosavePath(documentPath);
    std::cerr << "geosketch-studio: recovered the unsaved sketch " << recovered << "\n";
  }
  int code = Done;
  vtkSMPTools::LocalScope(vtkSMPTools::Config(vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend(), true),
    [&]()
    {
      studio::StudioWindow window(start, replay ? std::string() : documentPath);
      window.setAutosave(documentPath);
      if (!recovered.empty())
        window.say(QObject::tr("Recovered the unsaved sketch (%1)").arg(QString::fromStdString(recovered)));
      window.show();
      auto finish = [&]()
      {
        if (replay)
          studio::replayStrokes(window, strokes);
        else if (!window.upToDate())
        {
          QEventLoop loop;
          QObject::connect(&window, &studio::StudioWindow::modelUpToDate, &loop, &QEventLoop::quit);
          if (!window.upToDate())
            loop.exec();
        }
        if (!savePath.empty())
        {
          try
          {
            window.saveTo(savePath);
          }
          catch (const std::exception& e)
          {
            std::cerr << "error: " << savePath << ": " << e.what() << "\n";
            code = CannotWrite;
          }
        }
        if (!screenshotPath.empty())
        {
          QApplication::processEvents();
          if (!window.saveScreenshot(screenshotPath))
          {
            std::cerr << "error: " << screenshotPath << ": the screenshot cannot be written\n";
            code = CannotWrite;
          }
        }
        if (replay)
        {
          const std::vector<double>& t = window.penToModelTimes();
          std::vector<double> sorted = t;
          std::sort(sorted.begin(), sorted.end());
          // (As `geosketch replay` takes it: the middle one, or the mean of the two.)
          const std::size_t n = sorted.size();
          const double median = n == 0 ? 0.0 : n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
          std::cout << "{\"strokes\": " << t.size() << ", \"pen_to_model_median_ms\": " << median
                    << ", \"pen_to_model_max_ms\": " << (sorted.empty() ? 0.0 : sorted.back()) << "}\n"
                    << std::flush;
        }
        if (quit)
        {
          // (A replay's sketch is the document's: nothing of it to keep.)
          if (replay)
            studio::discardAutosave(documentPath);
          QApplication::exit(code);
        }
      };
      if (replay || quit || !savePath.empty() || !screenshotPath.empty())
        QTimer::singleShot(0, &window, finish);
      const int rc = app.exec();
      if (rc != Done && code == Done)
        code = rc;
    });
  return code;
}
