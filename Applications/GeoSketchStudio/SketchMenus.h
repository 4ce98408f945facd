// The menus both windows of GeoSketch Studio share, with the keys of
// desktop drawing programs: File (New map Ctrl+N, New section
// Ctrl+Shift+N, each in a window of its own; Open Ctrl+O, Save Ctrl+S,
// Export Ctrl+E, Screenshot, Background) and Edit (Undo Ctrl+Z, Redo
// Ctrl+Shift+Z and the platform's redo keys), Undo and Redo on the toolbar
// too. The window connects the actions to what it does.
#pragma once

class QAction;
class QMainWindow;
class QString;
class QToolBar;

namespace geosketch::studio
{
struct SketchActions
{
  QAction* undo = nullptr;
  QAction* redo = nullptr;
  QAction* open = nullptr;
  QAction* save = nullptr;
  QAction* exportModel = nullptr;
  QAction* screenshot = nullptr;
  QAction* background = nullptr;
};

/// Adds the menus to `window`, Undo and Redo to `bar`; `exportTip` and
/// `backgroundTip` say what Export writes and what picture Background takes.
SketchActions addSketchMenus(QMainWindow* window, QToolBar* bar, const QString& exportTip, const QString& backgroundTip);
}
