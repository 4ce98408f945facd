// The angle reader's digit network (DigitNetwork.h): its gradient against
// finite differences, a few steps of descent lowering the loss, its file
// written and read back (and files that are not one refused, named), and
// the input a digit's strokes make; and the shipped network on digits it
// never trained on (the held-out atlas), digit by digit.
#include "DigitCorpus.h"
#include "DigitNetwork.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <stdexcept>
#include <string>

using namespace geosketch;

namespace
{
DigitInput someInput(std::mt19937& random)
{
  // A ring and a bar: ink like a digit's.
  std::vector<Polyline2> strokes(2);
  const double r = std::uniform_real_distribution<double>(0.6, 1.2)(random);
  for (int k = 0; k <= 24; ++k)
    strokes[0].emplace_back(r * std::cos(k * M_PI / 12), 1.5 + r * std::sin(k * M_PI / 12));
  strokes[1] = { Point2(r, 1.5), Point2(r * 0.8, -1.5) };
  return digitInput(strokes);
}
}

TEST(DigitNetwork, GradientMatchesFiniteDifferences)
{
  std::mt19937 random(7);
  DigitNetwork network = DigitNetwork::random(random);
  // Biases off 0, so that no unit sits exactly at its ReLU's kink (the
  // paper around the ink would, with biases 0).
  std::uniform_real_distribution<float> bias(0.02f, 0.1f);
  for (std::vector<float>* b : { &network.parameters().b1, &network.parameters().b2, &network.parameters().b3 })
    for (float& x : *b)
      x = bias(random);
  const DigitInput input = someInput(random);
  DigitNetwork::Parameters gradient = network.parameters();
  gradient.zero();
  network.addGradient(input, 9, gradient);
  // Weights of every layer: the first and last of each vector, and some in between.
  std::vector<std::size_t> probes;
  for (std::size_t i = 0; i < network.parameters().size(); i += 97)
    probes.push_back(i);
  probes.push_back(network.parameters().size() - 1);
  int checked = 0, matched = 0;
  std::string off;
  for (std::size_t i : probes)
  {
    float* w = network.parameters().at(i);
    const float kept = *w, h = 1e-3f;
    DigitNetwork::Parameters unused = gradient;
    *w = kept + h;
    const double up = network.addGradient(input, 9, unused);
    *w = kept - h;
    const double down = network.addGradient(input, 9, unused);
    *w = kept;
    const double numeric = (up - down) / (2 * h), analytic = *gradient.at(i);
    // (ReLU and max-pooling have kinks: a finite step may cross one.)
    if (std::abs(numeric) < 1e-4 && std::abs(analytic) < 1e-4)
      continue;
    ++checked;
    if (std::abs(analytic - numeric) <= 2e-2 * std::max(std::abs(numeric), 1e-2))
      ++matched;
    else
      off += " " + std::to_string(i) + ": " + std::to_string(analytic) + " vs " + std::to_string(numeric);
  }
  // (Max-pooling has kinks where two units tie; a finite step may cross
  // one: a few weights of the first layers may be off, a wrong gradient
  // would put most of a layer off.)
  EXPECT_GT(checked, 80);
  EXPECT_GE(matched, checked * 97 / 100) << "off:" << off;
}

TEST(DigitNetwork, DescentLowersTheLoss)
{
  std::mt19937 random(11);
  DigitNetwork network = DigitNetwork::random(random);
  std::vector<DigitInput> inputs;
  for (int k = 0; k < 8; ++k)
    inputs.push_back(someInput(random));
  auto loss = [&]()
  {
    double total = 0;
    DigitNetwork::Parameters unused = network.parameters();
    for (std::size_t k = 0; k < inputs.size(); ++k)
      total += network.addGradient(inputs[k], static_cast<int>(k % 2) * 7, unused);
    return total;
  };
  const double before = loss();
  for (int step = 0; step < 20; ++step)
  {
    DigitNetwork::Parameters g = network.parameters();
    g.zero();
    for (std::size_t k = 0; k < inputs.size(); ++k)
      network.addGradient(inputs[k], static_cast<int>(k % 2) * 7, g);
    network.parameters().scaleAdd(g, -0.01f);
  }
  EXPECT_LT(loss(), 0.8 * before);
}

TEST(DigitNetwork, FileRoundTripAndBadFilesNamed)
{
  std::mt19937 random(3);
  const std::vector<DigitNetwork> written{ DigitNetwork::random(random), DigitNetwork::random(random) };
  const std::filesystem::path folder = std::filesystem::path(testing::TempDir()) / "geosketch-digit-network";
  std::filesystem::create_directories(folder);
  const std::string file = (folder / "two.network").string();
  DigitNetwork::write(file, written);
  EXPECT_FALSE(std::filesystem::exists(file + ".tmp"));
  const std::vector<DigitNetwork> read = DigitNetwork::read(file);
  ASSERT_EQ(read.size(), 2u);
  const DigitInput input = someInput(random);
  for (std::size_t k = 0; k < 2; ++k)
    EXPECT_EQ(read[k].classify(input), written[k].classify(input));
  // Not a network, a network cut short, a missing file: each an error naming the file.
  const std::string text = (folder / "text.network").string(), cut = (folder / "cut.network").string();
  std::ofstream(text) << "not a network";
  std::filesystem::copy_file(file, cut, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(cut, std::filesystem::file_size(file) / 2);
  for (const std::string& bad : { text, cut, (folder / "missing.network").string() })
  {
    try
    {
      DigitNetwork::read(bad);
      ADD_FAILURE() << bad << " read";
    }
    catch (const std::runtime_error& e)
    {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

TEST(DigitNetwork, InputIsTheDigitCentredAtTheReadersPen)
{
  // A tall stroke and the same drawn ten times larger give one input: the
  // ink's box is scaled to 20 pixels, centred in 28.
  const std::vector<Polyline2> small{ { Point2(0, 0), Point2(0.2, 1) } }, large{ { Point2(0, 0), Point2(2, 10) } };
  const DigitInput a = digitInput(small), b = digitInput(large);
  EXPECT_EQ(a, b);
  int top = 28, bottom = -1, left = 28, right = -1;
  for (int y = 0; y < 28; ++y)
    for (int x = 0; x < 28; ++x)
      if (a[static_cast<std::size_t>(y * 28 + x)] > 0.5f)
        top = std::min(top, y), bottom = std::max(bottom, y), left = std::min(left, x), right = std::max(right, x);
  EXPECT_GE(top, 3);
  EXPECT_LE(bottom, 24);
  EXPECT_NEAR((top + bottom) / 2.0, 13.5, 1.0);
  EXPECT_NEAR((left + right) / 2.0, 13.5, 1.5);
  EXPECT_EQ(digitInput({}), DigitInput{});
}

TEST(DigitNetwork, TheShippedNetworkReadsHeldOutDigits)
{
  // Samples 0-499 of each digit (never trained on), traced into strokes.
  const angles::DigitSamples atlas = angles::readDigitAtlas(GEOSKETCH_TESTING_DATA_DIR "/mnist-heldout.png");
  const std::vector<DigitNetwork> ensemble = DigitNetwork::read(GEOSKETCH_DATA_DIR "/tessdata/digits.network");
  int read = 0, total = 0;
  for (int d = 0; d < 10; ++d)
    for (std::size_t i = 0; i < atlas[static_cast<std::size_t>(d)].size(); i += 5)
    {
      const DigitInput input = digitInput(angles::traceDigit(atlas[static_cast<std::size_t>(d)][i]));
      std::array<float, 10> p{};
      for (const DigitNetwork& n : ensemble)
      {
        const auto q = n.classify(input);
        for (std::size_t k = 0; k < 10; ++k)
          p[k] += q[k];
      }
      read += std::max_element(p.begin(), p.end()) - p.begin() == d ? 1 : 0;
      ++total;
    }
  std::cout << "held-out digits read by the network: " << read << " of " << total << " (" << 100.0 * read / total << "%)\n";
  EXPECT_GE(double(read) / total, 0.955);
}
