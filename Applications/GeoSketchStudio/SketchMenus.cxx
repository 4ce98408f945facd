#include "SketchMenus.h"

#include "SketchFiles.h"

#include <QAction>
#include <QKeySequence>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QToolBar>

namespace geosketch::studio
{
SketchActions addSketchMenus(QMainWindow* window, QToolBar* bar, const QString& exportTip, const QString& backgroundTip)
{
  SketchActions a;
  QMenu* file = window->menuBar()->addMenu(QObject::tr("&File"));
  QAction* newMap = file->addAction(QObject::tr("New &map"));
  newMap->setShortcut(QKeySequence::New);
  newMap->setToolTip(QObject::tr("Sketch a new geologic map in a window of its own"));
  QObject::connect(newMap, &QAction::triggered, window, [] { openSketchWindow(SketchKind::Map, ""); });
  QAction* newSection = file->addAction(QObject::tr("New &section"));
  newSection->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
  newSection->setToolTip(QObject::tr("Sketch a new section (the layer-cake block) in a window of its own"));
  QObject::connect(newSection, &QAction::triggered, window, [] { openSketchWindow(SketchKind::Section, ""); });
  a.open = file->addAction(QObject::tr("&Open..."));
  a.open->setShortcut(QKeySequence::Open);
  a.save = file->addAction(QObject::tr("&Save"));
  a.save->setShortcut(QKeySequence::Save);
  file->addSeparator();
  a.exportModel = file->addAction(QObject::tr("&Export the model..."));
  a.exportModel->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  a.exportModel->setToolTip(exportTip);
  a.screenshot = file->addAction(QObject::tr("Save a screens&hot..."));
  a.screenshot->setToolTip(QObject::tr("Save the window as a PNG picture"));
  a.background = file->addAction(QObject::tr("&Background picture..."));
  a.background->setToolTip(backgroundTip);
  file->addSeparator();
  QAction* close = file->addAction(QObject::tr("&Close"));
  close->setShortcut(QKeySequence::Close);
  QObject::connect(close, &QAction::triggered, window, &QMainWindow::close);

  QMenu* edit = window->menuBar()->addMenu(QObject::tr("&Edit"));
  a.undo = edit->addAction(QObject::tr("&Undo"));
  a.undo->setShortcut(QKeySequence::Undo);
  a.redo = edit->addAction(QObject::tr("&Redo"));
  // (The platform's redo keys, and Ctrl+Shift+Z everywhere.)
  QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
  if (!redoKeys.contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)))
    redoKeys << QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z);
  a.redo->setShortcuts(redoKeys);
  bar->addAction(a.undo);
  bar->addAction(a.redo);
  return a;
}
}
