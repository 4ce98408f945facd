// A small convolutional network that tells one handwritten digit from its
// pen strokes: the second opinion of the angle reader (HandwrittenAngle.h)
// beside Tesseract. Its input is the digit's strokes drawn the way the
// reader draws a number (AngleImage.h), at a fixed size, in a 28 x 28 box;
// its output the ten digits' probabilities.
//
// The layers (LeNet's shape, small): a 5 x 5 convolution to 8 maps, ReLU,
// 2 x 2 max-pooling; a 5 x 5 convolution to 16 maps, ReLU, pooling; a fully
// connected layer of 64, ReLU; ten outputs, softmax. The weights are
// Data/tessdata/digits.network, trained by Testing/Tools/TrainDigitNetwork
// on MNIST digits traced into pen strokes (Scripts/angle-model).
//
// Several such networks trained from different seeds are kept together;
// the reader takes the mean of their probabilities.
//
// The class also gives the gradient of the cross-entropy for one example,
// which is what the training tool needs; the reader only classifies.
#pragma once

#include "AngleImage.h"
#include "Geometry2.h"

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace geosketch
{
/// The network's input: 28 x 28 values, rows from the top, 0 paper, 1 ink.
using DigitInput = std::array<float, 28 * 28>;

/// The strokes of one digit (map units, y up, any scale) as the network's
/// input: drawn with the reader's round pen, the ink's box scaled to 20
/// pixels on its longer side (the pen in proportion, as at the reader's
/// ink height) and centred in the 28 x 28 box.
DigitInput digitInput(const std::vector<Polyline2>& strokes);

class DigitNetwork
{
public:
  static constexpr int Side = 28;
  static constexpr int Maps1 = 8, Maps2 = 16, Hidden = 64, Classes = 10, Kernel = 5;
  static constexpr int Side1 = Side - Kernel + 1; // 24, then pooled to 12
  static constexpr int Side2 = Side1 / 2 - Kernel + 1; // 8, then pooled to 4
  static constexpr int Flat = Maps2 * (Side2 / 2) * (Side2 / 2); // 256

  /// Every weight and bias, in the order they are stored.
  struct Parameters
  {
    std::vector<float> w1, b1, w2, b2, w3, b3, w4, b4;
    /// The vectors above, in that order (the order they are stored in).
    std::array<std::vector<float>*, 8> vectors();
    std::array<const std::vector<float>*, 8> vectors() const;
    std::size_t size() const;
    float* at(std::size_t i); // (the i-th value over all the vectors in order)
    void scaleAdd(const Parameters& other, float factor); // this += factor * other
    void zero();
  };

  /// Weights drawn at random for training (He's initialisation).
  static DigitNetwork random(std::mt19937& random);
  /// Reads the networks of the file written by write() (an ensemble of one
  /// or more, trained alike from different seeds); throws
  /// std::runtime_error naming the file when it cannot be read or is not a
  /// digits network.
  static std::vector<DigitNetwork> read(const std::string& path);
  /// Writes the networks' weights (atomically: a temporary name, then renamed).
  static void write(const std::string& path, const std::vector<DigitNetwork>& networks);

  /// The ten digits' probabilities.
  std::array<float, Classes> classify(const DigitInput& input) const;

  /// Adds to `gradient` (shaped as the parameters) the gradient of the
  /// cross-entropy of `label` for this input; returns that cross-entropy.
  float addGradient(const DigitInput& input, int label, Parameters& gradient) const;

  Parameters& parameters() { return P; }
  const Parameters& parameters() const { return P; }

private:
  /// The layers' weights, all 0.
  static DigitNetwork zeros();
  struct Activations;
  void forward(const DigitInput& input, Activations& a) const;
  Parameters P;
};
}
