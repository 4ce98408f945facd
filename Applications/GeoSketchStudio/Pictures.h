// The pictures of GeoSketch Studio's windows: a screenshot written as PNG
// (a temporary name renamed), and a picture to trace over chosen with its
// extent on the sketch's plane.
#pragma once

#include "Geometry2.h"

#include <QImage>
#include <QString>

#include <optional>
#include <string>

class QWidget;

namespace geosketch::studio
{
/// Writes `image` to `path` as PNG; false when it cannot be written.
bool writePng(const QImage& image, const std::string& path);

struct TracingPicture
{
  QImage image;
  std::string path;
  Box2 extent;
};

/// Asks for a picture (a file dialog) and its extent (`start` offered;
/// `plane` names the coordinates: "map", "section"); none when the user
/// cancels or the picture does not read (said in a message box).
std::optional<TracingPicture> askTracingPicture(QWidget* parent, const Box2& start, const QString& plane);
}
