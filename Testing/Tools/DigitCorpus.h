// Handwritten numbers made of real MNIST digits, for the angle reader's
// training (Scripts/angle-model) and its evaluation (Testing/Kernel): the
// digit bitmaps read from the training script's binary file or from the
// held-out atlas, each digit traced into pen strokes (threshold, thinning,
// the skeleton followed into polylines), and numbers composed of one or two
// digits either as pen strokes or as the scanned bitmaps are.
#pragma once

#include "AngleImage.h"
#include "Geometry2.h"

#include <array>
#include <random>
#include <string>
#include <vector>

namespace geosketch::angles
{
constexpr int kDigitSize = 28;
/// One MNIST digit: 28 x 28, rows from the top, 0 background, 255 ink.
using DigitBitmap = std::vector<unsigned char>;
/// The samples of each digit, in the data set's order (sample i of digit d).
using DigitSamples = std::array<std::vector<DigitBitmap>, 10>;

/// The training script's file: "GSDIGITS" then, for digits 0-9, a
/// little-endian uint32 count and that many 784-byte bitmaps.
DigitSamples readDigitSamples(const std::string& path);
/// The held-out atlas (Testing/Data/mnist-heldout.png): for each digit ten
/// rows of 50 samples (sample 50 r + c at row 10 d + r, column c), black
/// ink on white.
DigitSamples readDigitAtlas(const std::string& path);

/// The digit's skeleton as strokes, in bitmap pixels with y up (0-28).
std::vector<Polyline2> traceDigit(const DigitBitmap& bitmap);

/// How a number is written with the pen.
struct Handwriting
{
  double penWidth = 5.0; // pixels of the rendered image (AnglePen::width)
  double gap = 4.0;      // between the digits' ink, in bitmap pixels
  double slant = 0.0;    // shear: x += slant * y
  double rotation = 0.0; // radians, the whole number
  double secondScale = 1.0; // the second digit's size relative to the first
  double secondShift = 0.0; // the second digit's vertical offset, bitmap pixels
};

/// The strokes of a number written with these digits' traced skeletons.
std::vector<Polyline2> composeNumberStrokes(
  const std::vector<std::vector<Polyline2>>& digits, const Handwriting& hand);
/// The digits' bitmaps side by side (gap in pixels, second digit shifted
/// down by `shift`), black on white, as a scan of the number would be.
GrayImage composeNumberScan(const std::vector<const DigitBitmap*>& digits, int gap, int shift);

/// The digit's strokes under a random smooth distortion (for training only):
/// an affine change of the digit's shape (scale, shear, rotation about its
/// centre) and an elastic displacement of up to about 1.5 bitmap pixels.
std::vector<Polyline2> distortDigit(const std::vector<Polyline2>& strokes, std::mt19937& random);

/// A random handwriting within the variation a pen gives.
Handwriting randomHandwriting(std::mt19937& random);

/// One number of the held-out evaluation.
struct HeldOutNumber
{
  int value = 0;
  std::vector<const DigitBitmap*> digits;
  Handwriting hand;
  int scanGap = 4;
};
/// Numbers 0-90, `copies` of each, composed from the held-out samples
/// 0-499 (in a fixed pseudo-random order), written with the default pen and
/// a mild, seeded variation of the spacing.
std::vector<HeldOutNumber> heldOutNumbers(const DigitSamples& atlas, int copies);
}
