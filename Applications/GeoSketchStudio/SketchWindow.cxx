#include "SketchWindow.h"

#include "Autosave.h"
#include "Pictures.h"
#include "SketchFiles.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

#include <QDateTime>
#include <QFileDialog>
#include <QLabel>
#include <QMessageBox>
#include <QStatusBar>

#include <exception>

namespace geosketch::studio
{
SketchWindow::SketchWindow(std::string path, QString documents, QString exports, bool section)
  : Path(std::move(path))
  , Documents(std::move(documents))
  , Exports(std::move(exports))
  , Section(section)
{
  View = new QVTKOpenGLNativeWidget;
  RenderWindow = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  Renderer = vtkSmartPointer<vtkRenderer>::New();
  Renderer->SetBackground(1, 1, 1);
  RenderWindow->AddRenderer(Renderer);
  View->setRenderWindow(RenderWindow);
  vtkNew<vtkInteractorStyleTrackballCamera> style; // (drag rotates, wheel zooms)
  RenderWindow->GetInteractor()->SetInteractorStyle(style);
  View->setMinimumSize(320, 240);
  Status = new QLabel;
  statusBar()->addWidget(Status, 1);
}

SketchWindow::~SketchWindow()
{
  WorkerThread.quit();
  WorkerThread.wait();
}

void SketchWindow::startWorker(QObject* worker)
{
  Worker = worker;
  Worker->moveToThread(&WorkerThread);
  connect(&WorkerThread, &QThread::finished, Worker, &QObject::deleteLater);
  connect(Worker, SIGNAL(failed(QString)), this, SLOT(changeFailed(QString)));
  WorkerThread.start();
}

void SketchWindow::request(const char* method, QGenericArgument first, QGenericArgument second)
{
  Requested.push_back(QDateTime::currentMSecsSinceEpoch());
  QMetaObject::invokeMethod(Worker, method, Qt::QueuedConnection, first, second);
}

qint64 SketchWindow::answered()
{
  const qint64 asked = Requested.front();
  Requested.pop_front();
  return asked;
}

void SketchWindow::modelShown(qint64 asked, bool first)
{
  if (!first)
    PenToModel.push_back(static_cast<double>(QDateTime::currentMSecsSinceEpoch() - asked));
  if (Requested.empty())
    Q_EMIT modelUpToDate();
}

void SketchWindow::changeFailed(const QString& message)
{
  Requested.pop_front();
  Status->setText(tr("The change could not be modelled: %1").arg(message));
  if (Requested.empty())
    Q_EMIT modelUpToDate();
}

void SketchWindow::say(const QString& message)
{
  Status->setText(message);
}

void SketchWindow::save()
{
  std::string path = Path;
  if (path.empty())
    path = QFileDialog::getSaveFileName(this, tr("Save the sketch"), QString(), Documents).toStdString();
  if (path.empty())
    return;
  try
  {
    saveTo(path);
    if (AutosaveKey)
      discardAutosave(*AutosaveKey, Section);
    Path = path;
    AutosaveKey = path;
    Status->setText(tr("Saved %1").arg(QString::fromStdString(path)));
  }
  catch (const std::exception& e)
  {
    QMessageBox::warning(this, tr("Save"), QString::fromStdString(e.what()));
  }
}

void SketchWindow::exportAs()
{
  const QString path = QFileDialog::getSaveFileName(this, tr("Export the model"), QString(), Exports);
  if (path.isEmpty())
    return;
  try
  {
    exportModel(path.toStdString());
    Status->setText(tr("Exported %1").arg(path));
  }
  catch (const std::exception& e)
  {
    QMessageBox::warning(this, tr("Export"), QString::fromStdString(e.what()));
  }
}

void SketchWindow::exportScreenshot()
{
  const QString path = QFileDialog::getSaveFileName(this, tr("Save a screenshot"), QString(), tr("PNG pictures (*.png)"));
  if (path.isEmpty())
    return;
  if (saveScreenshot(path.toStdString()))
    Status->setText(tr("Saved %1").arg(path));
  else
    QMessageBox::warning(this, tr("Screenshot"), tr("%1 cannot be written").arg(path));
}

bool SketchWindow::saveScreenshot(const std::string& path)
{
  return writePng(screenshot(), path);
}

QImage SketchWindow::screenshot()
{
  RenderWindow->Render();
  return grab().toImage();
}

void SketchWindow::open()
{
  const QString path =
    QFileDialog::getOpenFileName(this, tr("Open a map or a section"), QString(), tr("Sketches (*.json)"));
  if (path.isEmpty())
    return;
  try
  {
    const SketchKind kind = sketchKindOf(path.toStdString());
    if ((kind == SketchKind::Section) != Section)
      openSketchWindow(kind, path.toStdString());
    else
      openDocument(path.toStdString());
  }
  catch (const std::exception& e)
  {
    QMessageBox::warning(this, tr("Open"), QString::fromStdString(e.what()));
  }
}

bool SketchWindow::setBackground(const std::string& path, const Box2& extent)
{
  QImage image;
  if (!path.empty() && !image.load(QString::fromStdString(path)))
    return false;
  showBackground(image, extent);
  return true;
}

void SketchWindow::chooseBackground()
{
  if (!hasSketch())
    return;
  if (auto picture = askTracingPicture(this, sketchBox(), Section ? tr("section") : tr("map")))
    showBackground(picture->image, picture->extent);
}
}
