#include "SectionReplay.h"

#include "SectionCanvas.h"
#include "SectionWindow.h"

#include <QApplication>
#include <QEventLoop>
#include <QKeyEvent>
#include <QMouseEvent>

#include <algorithm>

namespace geosketch::studio
{
namespace
{
void send(SectionCanvas* canvas, QEvent::Type type, const QPointF& at, Qt::MouseButton button,
  Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers = Qt::NoModifier)
{
  QMouseEvent event(type, at, canvas->mapToGlobal(at.toPoint()), button, buttons, modifiers);
  QApplication::sendEvent(canvas, &event);
}

void drag(SectionCanvas* canvas, const Polyline2& points)
{
  if (points.empty())
    return;
  send(canvas, QEvent::MouseButtonPress, canvas->toWidget(points.front()), Qt::LeftButton, Qt::LeftButton);
  for (std::size_t i = 1; i < points.size(); ++i)
    send(canvas, QEvent::MouseMove, canvas->toWidget(points[i]), Qt::NoButton, Qt::LeftButton);
  send(canvas, QEvent::MouseButtonRelease, canvas->toWidget(points.back()), Qt::LeftButton, Qt::NoButton);
}

void click(SectionCanvas* canvas, const QPointF& at, Qt::KeyboardModifiers modifiers)
{
  send(canvas, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton, modifiers);
  send(canvas, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton, modifiers);
}

void waitForModel(SectionWindow& window)
{
  if (window.upToDate())
    return;
  QEventLoop loop;
  QObject::connect(&window, &SectionWindow::modelUpToDate, &loop, &QEventLoop::quit);
  if (!window.upToDate())
    loop.exec();
}
}

void replaySectionStrokes(SectionWindow& window, const std::vector<SectionStroke>& strokes, std::vector<std::string>* problems)
{
  SectionCanvas* canvas = window.canvas();
  waitForModel(window);
  auto problem = [&](std::size_t i, const std::string& what)
  {
    if (problems)
      problems->push_back("stroke " + std::to_string(i) + ": " + what);
  };
  // The Select pen's clicks: on each boundary (Shift after the first), or
  // beside the section to pick nothing.
  auto selectBoundaries = [&](std::size_t i, std::vector<int> boundaries)
  {
    window.choosePen(SectionPen::Select);
    canvas->fit();
    click(canvas, canvas->toWidget(Point2(0, 0)) - QPointF(10, -10), Qt::NoModifier); // (outside: nothing)
    std::vector<int> clicked;
    for (int k : boundaries)
    {
      if (std::find(clicked.begin(), clicked.end(), k) != clicked.end())
        continue;
      const std::optional<QPointF> at = canvas->boundaryPoint(k);
      if (!at)
      {
        problem(i, "boundary " + std::to_string(k) + " cannot be picked on the canvas");
        continue;
      }
      click(canvas, *at, clicked.empty() ? Qt::NoModifier : Qt::ShiftModifier);
      clicked.push_back(k);
    }
  };
  for (std::size_t i = 0; i < strokes.size(); ++i)
  {
    const SectionStroke& s = strokes[i];
    switch (s.op)
    {
      case SectionOp::Boundary:
        window.choosePen(SectionPen::Boundary);
        drag(canvas, s.points);
        break;
      case SectionOp::Redraw:
        selectBoundaries(i, { s.boundary });
        window.choosePen(SectionPen::Redraw);
        drag(canvas, s.points);
        break;
      case SectionOp::Fold:
        selectBoundaries(i, s.allBoundaries ? std::vector<int>{} : s.boundaries);
        window.choosePen(SectionPen::Fold);
        drag(canvas, s.points);
        break;
      case SectionOp::Fault:
        window.choosePen(SectionPen::Fault);
        drag(canvas, s.points);
        drag(canvas, { s.forceFrom, s.forceTo });
        break;
      case SectionOp::Texture:
      {
        selectBoundaries(i, {});
        if (const std::optional<QPointF> at = canvas->layerPoint(s.layer))
          click(canvas, *at, Qt::NoModifier);
        else
          problem(i, "layer " + std::to_string(s.layer) + " cannot be picked on the canvas");
        window.choosePen(SectionPen::Texture);
        for (const Polyline2& guide : s.guides)
          drag(canvas, guide);
        if (s.guides.size() == 1)
        {
          QKeyEvent enter(QEvent::KeyPress, Qt::Key_Return, Qt::NoModifier);
          QApplication::sendEvent(canvas, &enter);
        }
        break;
      }
      case SectionOp::Draw:
        window.chooseFace(s.view);
        window.chooseDrawColor(s.color);
        window.chooseDrawWidth(s.width);
        window.choosePen(SectionPen::Draw);
        drag(canvas, s.points);
        break;
    }
    QApplication::processEvents();
    waitForModel(window);
  }
  window.choosePen(SectionPen::Boundary);
  canvas->clearSelection();
  canvas->fit();
}
}
