// AngleImage: the `angle` strokes drawn black on white, the ink scaled to a
// fixed height and padded; and the same layout for an existing image.
#include "AngleImage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace geosketch;

namespace
{
struct InkBox
{
  int xmin = 1 << 30, xmax = -1, ymin = 1 << 30, ymax = -1;
};

InkBox inkBox(const GrayImage& image, int threshold = 128)
{
  InkBox box;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.at(x, y) < threshold)
      {
        box.xmin = std::min(box.xmin, x);
        box.xmax = std::max(box.xmax, x);
        box.ymin = std::min(box.ymin, y);
        box.ymax = std::max(box.ymax, y);
      }
  return box;
}
}

TEST(AngleImage, InkScaledToItsHeightAndPadded)
{
  // A "1" (a vertical bar) and a "7", in map units far from the origin.
  const std::vector<Polyline2> strokes{ { Point2(5000, 2000), Point2(5000, 2300) },
    { Point2(5100, 2300), Point2(5250, 2300), Point2(5150, 2000) } };
  AnglePen pen;
  const GrayImage image = renderAngleImage(strokes, pen);
  ASSERT_EQ(image.pixels.size(), static_cast<size_t>(image.width) * image.height);
  EXPECT_EQ(image.height, 40 + 2 * 12);
  const InkBox box = inkBox(image);
  // The ink (pen included) is 40 px high, 12 px of white above and below.
  EXPECT_NEAR(box.ymax - box.ymin + 1, 40, 1.5);
  EXPECT_NEAR(box.ymin, 12, 1);
  EXPECT_NEAR(box.xmin, 12, 1);
  EXPECT_NEAR(image.width - 1 - box.xmax, 12, 1);
  // Width: 250 units of 300 scaled to 35 px of centre line plus the pen.
  EXPECT_NEAR(box.xmax - box.xmin + 1, 250.0 / 300.0 * 35 + 5, 1.5);
  // Black ink, white paper: the bar's centre is black, a pixel between the
  // strokes white, and the pen is about 5 px wide.
  const int barX = box.xmin + 2, midY = image.height / 2;
  EXPECT_EQ(image.at(barX, midY), 0);
  EXPECT_EQ(image.at(box.xmin + 10, midY), 255);
  int dark = 0;
  for (int x = box.xmin; x < box.xmin + 9; ++x)
    dark += image.at(x, midY) < 128;
  EXPECT_NEAR(dark, 5, 1);
}

TEST(AngleImage, YUpInMapUnitsIsUpInTheImage)
{
  // An "L": the long bar's foot (lowest y on the map) is at the image's bottom.
  const std::vector<Polyline2> strokes{ { Point2(0, 10), Point2(0, 0), Point2(6, 0) } };
  const GrayImage image = renderAngleImage(strokes);
  const InkBox box = inkBox(image);
  EXPECT_LT(image.at(box.xmax - 1, box.ymax - 1), 128); // the foot at the bottom right
  EXPECT_EQ(image.at(box.xmax - 1, box.ymin + 1), 255); // nothing at the top right
}

TEST(AngleImage, NoInkIsAWhiteImage)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const std::vector<Polyline2>& strokes :
    { std::vector<Polyline2>{}, std::vector<Polyline2>{ {} }, std::vector<Polyline2>{ { Point2(nan, 1) } } })
  {
    const GrayImage image = renderAngleImage(strokes);
    EXPECT_GT(image.width, 0);
    EXPECT_FALSE(hasInk(image));
  }
  // A non-finite point is skipped, the rest drawn.
  const GrayImage image = renderAngleImage({ { Point2(0, 0), Point2(nan, 5), Point2(0, 10) } });
  EXPECT_TRUE(hasInk(image));
}

TEST(AngleImage, ADotIsDrawn)
{
  const GrayImage image = renderAngleImage({ { Point2(3, 3) } });
  EXPECT_TRUE(hasInk(image));
}

TEST(AngleImage, NormalisingAScanLaysItOutAsTheStrokesAre)
{
  // A 300 x 200 scan with a dark 30 x 90 block at (100, 50): the ink comes
  // back 40 px high, 12 px from the edges.
  GrayImage scan;
  scan.width = 300;
  scan.height = 200;
  scan.pixels.assign(300 * 200, 230);
  for (int y = 50; y < 140; ++y)
    for (int x = 100; x < 130; ++x)
      scan.pixels[y * 300 + x] = 20;
  const GrayImage image = normaliseAngleImage(scan);
  EXPECT_EQ(image.height, 64);
  const InkBox box = inkBox(image);
  EXPECT_NEAR(box.ymax - box.ymin + 1, 40, 2);
  EXPECT_NEAR(box.xmax - box.xmin + 1, 40.0 * 30 / 90, 2);
  EXPECT_NEAR(box.ymin, 12, 2);
  EXPECT_NEAR(box.xmin, 12, 2);
  // A blank page has no ink.
  GrayImage blank = scan;
  std::fill(blank.pixels.begin(), blank.pixels.end(), 250);
  EXPECT_FALSE(hasInk(normaliseAngleImage(blank)));
}
