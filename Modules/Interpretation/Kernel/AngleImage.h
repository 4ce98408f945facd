// The image a handwritten angle is read from: the `angle` pen's strokes
// rendered black on white with a thick round pen, the ink scaled to a fixed
// height and padded (what the digits model was trained on); and the same
// normalisation for an image that already exists (a scan or a photograph).
#pragma once

#include "Geometry2.h"

#include <vector>

namespace geosketch
{
/// An 8-bit grayscale image, rows from the top, 0 black, 255 white.
struct GrayImage
{
  int width = 0;
  int height = 0;
  std::vector<unsigned char> pixels; // width * height, row after row

  unsigned char at(int x, int y) const { return pixels[static_cast<size_t>(y) * width + x]; }
};

/// How the angle strokes are drawn into the image (pixels).
struct AnglePen
{
  double inkHeight = 40.0; // the ink, pen included, is scaled to this height
  double width = 5.0;      // the pen's diameter
  int padding = 12;        // white on every side of the ink
};

/// The ink height and padding every image is normalised to before it is read.
constexpr double kAngleInkHeight = 40.0;
constexpr int kAnglePadding = 12;

/// Renders strokes (map units, y up, any scale) with a round antialiased pen:
/// the ink's bounding box is scaled uniformly to `pen.inkHeight` pixels high
/// (a drawing wider than 8 times its height is scaled by its width instead)
/// and centred with `pen.padding` white pixels around it. Non-finite points are
/// skipped; no ink gives an all-white image of the padded ink height.
GrayImage renderAngleImage(const std::vector<Polyline2>& strokes, const AnglePen& pen = {});

/// The ink of a gray image (pixels darker than `inkThreshold`) cropped,
/// scaled (bilinear) to `inkHeight` pixels high and padded with white, as
/// renderAngleImage lays out its strokes. An image without ink comes back
/// as an all-white image of the padded ink height.
GrayImage normaliseAngleImage(const GrayImage& image, double inkHeight = kAngleInkHeight,
  int padding = kAnglePadding, int inkThreshold = 160);

/// Whether the image has any pixel darker than the threshold.
bool hasInk(const GrayImage& image, int inkThreshold = 160);
}
