#include "AngleImage.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace geosketch
{
namespace
{
GrayImage whiteImage(int width, int height)
{
  GrayImage image;
  image.width = std::max(width, 1);
  image.height = std::max(height, 1);
  image.pixels.assign(static_cast<size_t>(image.width) * image.height, 255);
  return image;
}

double distanceToSegment(const Point2& p, const Point2& a, const Point2& b)
{
  const Point2 ab = b - a;
  const double length2 = ab.squaredNorm();
  double t = length2 > 0 ? (p - a).dot(ab) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// Darkens the pixels the round pen covers along segment a-b (pixel
// coordinates, y down): coverage from the distance of the pixel centre
// to the segment, one pixel of antialiasing at the pen's edge.
void stampSegment(GrayImage& image, const Point2& a, const Point2& b, double radius)
{
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min(a.x(), b.x()) - radius - 1)));
  const int x1 = std::min(image.width - 1, static_cast<int>(std::ceil(std::max(a.x(), b.x()) + radius + 1)));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min(a.y(), b.y()) - radius - 1)));
  const int y1 = std::min(image.height - 1, static_cast<int>(std::ceil(std::max(a.y(), b.y()) + radius + 1)));
  for (int y = y0; y <= y1; ++y)
  {
    for (int x = x0; x <= x1; ++x)
    {
      const double d = distanceToSegment(Point2(x + 0.5, y + 0.5), a, b);
      const double coverage = std::clamp(radius + 0.5 - d, 0.0, 1.0);
      if (coverage <= 0)
      {
        continue;
      }
      unsigned char& pixel = image.pixels[static_cast<size_t>(y) * image.width + x];
      const auto value = static_cast<unsigned char>(std::lround(255.0 * (1.0 - coverage)));
      pixel = std::min(pixel, value);
    }
  }
}
}

bool hasInk(const GrayImage& image, int inkThreshold)
{
  return std::any_of(image.pixels.begin(), image.pixels.end(),
    [inkThreshold](unsigned char v) { return v < inkThreshold; });
}

GrayImage renderAngleImage(const std::vector<Polyline2>& strokes, const AnglePen& pen)
{
  const int padding = std::max(pen.padding, 0);
  const double inkHeight = std::max(pen.inkHeight, 1.0);
  const double penWidth = std::clamp(pen.width, 0.5, inkHeight);
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
  double ymin = xmin, ymax = -xmin;
  std::vector<Polyline2> finite;
  for (const Polyline2& stroke : strokes)
  {
    Polyline2 points;
    for (const Point2& p : stroke)
    {
      if (std::isfinite(p.x()) && std::isfinite(p.y()))
      {
        points.push_back(p);
        xmin = std::min(xmin, p.x());
        xmax = std::max(xmax, p.x());
        ymin = std::min(ymin, p.y());
        ymax = std::max(ymax, p.y());
      }
    }
    if (!points.empty())
    {
      finite.push_back(std::move(points));
    }
  }
  const int fullHeight = static_cast<int>(std::lround(inkHeight)) + 2 * padding;
  if (finite.empty())
  {
    return whiteImage(fullHeight, fullHeight);
  }
  // The pen's centre line spans inkHeight - penWidth; the pen adds half its
  // width on every side.
  const double span = inkHeight - penWidth;
  const double extent = std::max(ymax - ymin, (xmax - xmin) / 8.0);
  const double scale = extent > 0 ? span / extent : 1.0;
  const double inkWidth = (xmax - xmin) * scale + penWidth;
  const int width = static_cast<int>(std::ceil(inkWidth)) + 2 * padding;
  GrayImage image = whiteImage(width, fullHeight);
  const double left = padding + 0.5 * (width - 2 * padding - inkWidth) + 0.5 * penWidth;
  const double top = padding + 0.5 * (inkHeight - (ymax - ymin) * scale);
  auto toPixel = [&](const Point2& p) {
    return Point2(left + (p.x() - xmin) * scale, top + (ymax - p.y()) * scale);
  };
  const double radius = 0.5 * penWidth;
  for (const Polyline2& stroke : finite)
  {
    if (stroke.size() == 1)
    {
      stampSegment(image, toPixel(stroke[0]), toPixel(stroke[0]), radius);
    }
    for (size_t i = 1; i < stroke.size(); ++i)
    {
      stampSegment(image, toPixel(stroke[i - 1]), toPixel(stroke[i]), radius);
    }
  }
  return image;
}

GrayImage normaliseAngleImage(const GrayImage& image, double inkHeight, int padding, int inkThreshold)
{
  padding = std::max(padding, 0);
  const int fullHeight = static_cast<int>(std::lround(std::max(inkHeight, 1.0))) + 2 * padding;
  int xmin = image.width, xmax = -1, ymin = image.height, ymax = -1;
  for (int y = 0; y < image.height; ++y)
  {
    for (int x = 0; x < image.width; ++x)
    {
      if (image.at(x, y) < inkThreshold)
      {
        xmin = std::min(xmin, x);
        xmax = std::max(xmax, x);
        ymin = std::min(ymin, y);
        ymax = std::max(ymax, y);
      }
    }
  }
  if (xmax < 0)
  {
    return whiteImage(fullHeight, fullHeight);
  }
  // The ink box, one pixel wider on every side so that antialiased edges
  // lighter than the threshold are kept.
  const double bx0 = std::max(xmin - 1, 0), by0 = std::max(ymin - 1, 0);
  const double bx1 = std::min(xmax + 2, image.width), by1 = std::min(ymax + 2, image.height);
  const double scale = std::min(inkHeight / (by1 - by0), 8.0 * inkHeight / (bx1 - bx0));
  const int inkWidth = std::max(1, static_cast<int>(std::lround((bx1 - bx0) * scale)));
  const int inkRows = std::max(1, static_cast<int>(std::lround((by1 - by0) * scale)));
  GrayImage out = whiteImage(inkWidth + 2 * padding, fullHeight);
  const int top = padding + (fullHeight - 2 * padding - inkRows) / 2;
  for (int y = 0; y < inkRows; ++y)
  {
    const double sy = std::clamp(by0 + (y + 0.5) / scale - 0.5, 0.0, image.height - 1.0);
    const int iy = std::min(static_cast<int>(sy), image.height - 2 < 0 ? 0 : image.height - 2);
    const double fy = image.height > 1 ? sy - iy : 0.0;
    const int iy1 = std::min(iy + 1, image.height - 1);
    for (int x = 0; x < inkWidth; ++x)
    {
      const double sx = std::clamp(bx0 + (x + 0.5) / scale - 0.5, 0.0, image.width - 1.0);
      const int ix = std::min(static_cast<int>(sx), image.width - 2 < 0 ? 0 : image.width - 2);
      const double fx = image.width > 1 ? sx - ix : 0.0;
      const int ix1 = std::min(ix + 1, image.width - 1);
      const double v = (1 - fy) * ((1 - fx) * image.at(ix, iy) + fx * image.at(ix1, iy)) +
        fy * ((1 - fx) * image.at(ix, iy1) + fx * image.at(ix1, iy1));
      out.pixels[static_cast<size_t>(top + y) * out.width + padding + x] =
        static_cast<unsigned char>(std::clamp(std::lround(v), 0L, 255L));
    }
  }
  return out;
}
}
