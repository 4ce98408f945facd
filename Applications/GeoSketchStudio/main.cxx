// `geosketch-studio [DOCUMENT.json] [--replay] [--save OUT.json]
// [--screenshot OUT.png] [--quit]` (cli.md): the sketching application on
// a map document or a section document, by its format (a new 1 km map
// without one). --replay draws the document's strokes into an empty sketch
// of the same map or section through the canvas (StrokeReplay.h,
// SectionReplay.h), --save writes the document once the model is up to
// date, --screenshot the whole window, --quit exits afterwards: 0, or 2 for
// an unusable document or arguments, 1 when a file cannot be written.
// Every change is autosaved (Autosave.h); opening a document whose sketch
// was not saved brings that sketch back.
#include "Autosave.h"
#include "SectionReplay.h"
#include "SectionWindow.h"
#include "SketchFiles.h"
#include "StrokeReplay.h"
#include "StudioWindow.h"

#include "DocumentError.h"
#include "LargeBuffer.h"
#include "MapDocumentIO.h"
#include "SectionDocument.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkSMPTools.h"

#include <QApplication>
#include <QEventLoop>
#include <QSurfaceFormat>
#include <QTimer>

#include <algorithm>
#include <iostream>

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

/// The document at `path` (empty: a new one), read with `read`; its
/// warnings said on stderr.
template <class Document, class Read>
Document readDocument(const std::string& path, Document fresh, Read read)
{
  if (path.empty())
    return fresh;
  std::vector<std::string> warnings;
  Document document = read(path, &warnings);
  for (const std::string& w : warnings)
    std::cerr << "warning: " << w << "\n";
  return document;
}

/// Runs the application on `window` (a map or a section window) as the
/// command line asks: replays `replay` (when given) through its canvas, then
/// saves, takes the screenshot, says the replay's times and quits.
template <class Window, class Replay>
int run(QApplication& app, Window& window, const std::string& documentPath, const std::string& savePath,
  const std::string& screenshotPath, bool replay, bool quit, bool section, Replay replayStrokes)
{
  int code = Done;
  window.show();
  auto finish = [&]()
  {
    if (replay)
      replayStrokes();
    else if (!window.upToDate())
    {
      QEventLoop loop;
      QObject::connect(&window, &Window::modelUpToDate, &loop, &QEventLoop::quit);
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
        studio::discardAutosave(documentPath, section);
      QApplication::exit(code);
    }
  };
  if (replay || quit || !savePath.empty() || !screenshotPath.empty())
    QTimer::singleShot(0, &window, finish);
  const int rc = app.exec();
  if (rc != Done && code == Done)
    code = rc;
  return code;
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

  // The document, a map or a section by its format.
  const studio::SketchKind kind = documentPath.empty() ? studio::SketchKind::Map : studio::sketchKindOf(documentPath);
  MapDocument map;
  SectionDocument section;
  try
  {
    if (kind == studio::SketchKind::Section)
      section = readDocument(documentPath, studio::newSectionDocument(),
        [](const std::string& p, std::vector<std::string>* w) { return readSectionDocument(p, w); });
    else
      map = readDocument(documentPath, studio::newMapDocument(),
        [](const std::string& p, std::vector<std::string>* w) { return readMapDocument(p, w); });
  }
  catch (const DocumentError& e)
  {
    std::cerr << "error: " << e.what() << "\n";
    return Unusable;
  }

  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("GeoSketch Studio");

  int code = Done;
  vtkSMPTools::LocalScope(vtkSMPTools::Config(vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend(), true),
    [&]()
    {
      // Where to start: an empty sketch of the document for a replay, else
      // the document, or the sketch of it that was not saved (a crash, a
      // kill), which comes back as it was.
      std::string recovered;
      auto start = [&](auto document)
      {
        if (replay)
          document.strokes.clear();
        else if (auto saved = studio::recoverAutosave(documentPath, document))
        {
          document = *saved;
          recovered = studio::autosavePath(documentPath, kind == studio::SketchKind::Section);
          std::cerr << "geosketch-studio: recovered the unsaved sketch " << recovered << "\n";
        }
        return document;
      };
      const QString recoveredSay = QObject::tr("Recovered the unsaved sketch (%1)");
      if (kind == studio::SketchKind::Section)
      {
        studio::SectionWindow window(start(section), replay ? std::string() : documentPath);
        window.setAutosave(documentPath);
        if (!recovered.empty())
          window.say(recoveredSay.arg(QString::fromStdString(recovered)));
        code = run(app, window, documentPath, savePath, screenshotPath, replay, quit, true,
          [&]
          {
            std::vector<std::string> problems;
            studio::replaySectionStrokes(window, section.strokes, &problems);
            for (const std::string& p : problems)
              std::cerr << "warning: " << documentPath << ": " << p << "\n";
          });
      }
      else
      {
        studio::StudioWindow window(start(map), replay ? std::string() : documentPath);
        window.setAutosave(documentPath);
        if (!recovered.empty())
          window.say(recoveredSay.arg(QString::fromStdString(recovered)));
        code = run(app, window, documentPath, savePath, screenshotPath, replay, quit, false,
          [&] { studio::replayStrokes(window, map.strokes); });
      }
    });
  return code;
}
