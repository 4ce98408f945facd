// The dip angle handwritten with the `angle` pen, read with Tesseract's LSTM
// engine and GeoSketch's digits model (Data/tessdata/digits.traineddata,
// trained by Scripts/angle-model). The model is looked for in
// $GEOSKETCH_TESSDATA when that is set, else in the source tree's
// Data/tessdata, else in <executable>/../share/geosketch/tessdata.
#pragma once

#include "Geometry2.h"

#include <optional>
#include <string>
#include <vector>

namespace geosketch
{
struct AngleReading
{
  std::optional<int> value; // the angle, 0-90; empty when unreadable or out of range
  std::string text;         // what was read (digits), for messages
  std::string problem;      // why there is no value ("no digits read", "91 is outside 0-90", ...)
  double confidence = 0.0;  // 0-100: the probability of the least sure digit (the digit network's and Tesseract's together), or Tesseract's mean confidence where Tesseract read alone
};

/// Reads the handwritten angle drawn by these strokes (the `angle` pen), with the shipped digits model.
/// Thread-safe. Throws std::runtime_error only when the model cannot be loaded (naming where it looked).
AngleReading readHandwrittenAngle(const std::vector<Polyline2>& strokes);

/// The same for an image (8-bit gray, black on white), e.g. a scanned or photographed number.
AngleReading readAngleImage(const std::vector<unsigned char>& gray, int width, int height);
}
