#include "StrokeReplay.h"

#include "MapCanvas.h"
#include "StudioWindow.h"

#include <QApplication>
#include <QEventLoop>
#include <QMouseEvent>

#include <algorithm>
#include <cmath>

namespace geosketch::studio
{
namespace
{
void send(MapCanvas* canvas, QEvent::Type type, const QPointF& at, Qt::MouseButton button, Qt::MouseButtons buttons,
  unsigned long timestamp)
{
  QMouseEvent event(type, at, canvas->mapToGlobal(at.toPoint()), button, buttons, Qt::NoModifier);
  event.setTimestamp(timestamp);
  QApplication::sendEvent(canvas, &event);
}

void waitForModel(StudioWindow& window)
{
  if (window.upToDate())
    return;
  QEventLoop loop;
  QObject::connect(&window, &StudioWindow::modelUpToDate, &loop, &QEventLoop::quit);
  if (!window.upToDate())
    loop.exec();
}
}

void replayStrokes(StudioWindow& window, const std::vector<Stroke>& strokes)
{
  MapCanvas* canvas = window.canvas();
  waitForModel(window);
  // Event times: a stroke's own (seconds) where it has them, on one clock
  // across strokes as the pen took them; else 10 ms a point, 100 ms between
  // strokes (no pause that would end a symbol).
  const unsigned long base = 1000;
  unsigned long clock = base;
  for (const Stroke& s : strokes)
  {
    if (s.points.empty())
      continue;
    window.choosePen(s.pen);
    if (s.pen == Pen::Contact)
    {
      window.chooseRock(s.rock);
      window.chooseSide(s.side);
    }
    canvas->setGroup(s.group);
    if (s.zoom && std::isfinite(*s.zoom) && *s.zoom > 0)
      canvas->setView(*s.zoom, s.points.front());
    else
      canvas->fit();
    const bool timed = s.time.size() == s.points.size();
    const unsigned long start = clock;
    auto timeAt = [&](std::size_t i)
    {
      if (timed)
        return base + static_cast<unsigned long>(std::llround(1000.0 * std::max(0.0, s.time[i])));
      return start + 10 * static_cast<unsigned long>(i);
    };
    send(canvas, QEvent::MouseButtonPress, canvas->toWidget(s.points.front()), Qt::LeftButton, Qt::LeftButton, timeAt(0));
    for (std::size_t i = 1; i < s.points.size(); ++i)
      send(canvas, QEvent::MouseMove, canvas->toWidget(s.points[i]), Qt::NoButton, Qt::LeftButton, timeAt(i));
    send(canvas, QEvent::MouseButtonRelease, canvas->toWidget(s.points.back()), Qt::LeftButton, Qt::NoButton,
      timeAt(s.points.size() - 1));
    clock = timeAt(s.points.size() - 1) + 100;
    QApplication::processEvents();
    waitForModel(window);
  }
  canvas->fit();
}
}
