// The handwritten angle reader on numbers it never trained on: numbers 0-90
// composed of the held-out MNIST samples 0-499 (Testing/Data/mnist-heldout.png,
// never used by the training in Scripts/angle-model), drawn as the `angle`
// pen draws them (each digit traced into strokes, rendered by AngleImage) and
// as the scans are. Also: out-of-range values reported, not clamped; no ink
// unreadable; a missing model a clear error.
#include "AngleImage.h"
#include "DigitCorpus.h"
#include "HandwrittenAngle.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>

using namespace geosketch;
using namespace geosketch::angles;

namespace
{
const std::string Atlas = GEOSKETCH_TESTING_DATA_DIR "/mnist-heldout.png";
// The shares read exactly must not fall below these. The target for the pen
// is 97%; the shipped models read 93.2% of the held-out pen numbers (933 of
// 1001, 37 of them read as another angle) and 94.3% of the scanned ones (944
// of 1001): the floors are those figures less about one percent, and the
// wrong values may grow by about a fifth, so that a retrained model that
// reads worse fails here (Documentation/handwritten-angles.md).
constexpr double PenTarget = 0.97;
constexpr double PenFloor = 0.92;
constexpr int PenWrongCeiling = 45;
constexpr double ScanFloor = 0.93;

const DigitSamples& heldOut()
{
  static const DigitSamples atlas = readDigitAtlas(Atlas);
  return atlas;
}

std::vector<Polyline2> penStrokes(const HeldOutNumber& number)
{
  std::vector<std::vector<Polyline2>> traced;
  for (const DigitBitmap* digit : number.digits)
    traced.push_back(traceDigit(*digit));
  return composeNumberStrokes(traced, number.hand);
}

// The held-out number 95 (digits 9 and 5 of the held-out samples).
HeldOutNumber ninetyFive(int k)
{
  HeldOutNumber n;
  n.value = 95;
  n.digits = { &heldOut()[9][7 * k + 3], &heldOut()[5][11 * k + 5] };
  n.hand.gap = 4;
  return n;
}
}

TEST(HandwrittenAngle, HeldOutNumbersDrawnWithThePen)
{
  // 11 of each number 0-90: 1001 numbers.
  const std::vector<HeldOutNumber> numbers = heldOutNumbers(heldOut(), 11);
  int exact = 0, wrongValue = 0;
  std::string misread;
  for (const HeldOutNumber& n : numbers)
  {
    const AngleReading reading = readHandwrittenAngle(penStrokes(n));
    if (reading.value == n.value)
      ++exact;
    else if (misread.size() < 400)
      misread += std::to_string(n.value) + "->" + (reading.text.empty() ? "?" : reading.text) + (reading.value ? " " : "(no value) ");
    wrongValue += reading.value.has_value() && *reading.value != n.value;
    // A value is always in 0-90 and agrees with the text read.
    if (reading.value)
    {
      EXPECT_GE(*reading.value, 0);
      EXPECT_LE(*reading.value, 90);
      EXPECT_EQ(std::to_string(*reading.value), reading.text);
      EXPECT_TRUE(reading.problem.empty());
    }
    else
    {
      EXPECT_FALSE(reading.problem.empty());
    }
  }
  const double share = double(exact) / numbers.size();
  std::cout << "held-out numbers drawn with the pen: " << exact << " of " << numbers.size() << " read exactly ("
            << 100.0 * share << "%), " << wrongValue << " read as another angle\n";
  EXPECT_GE(share, PenFloor) << "misread: " << misread;
  EXPECT_LE(wrongValue, PenWrongCeiling) << "misread: " << misread;
  if (share < PenTarget)
    std::cout << "(below the target of " << 100.0 * PenTarget << "%; misread: " << misread << ")\n";
}

TEST(HandwrittenAngle, HeldOutNumbersAsScanned)
{
  const std::vector<HeldOutNumber> numbers = heldOutNumbers(heldOut(), 11);
  int exact = 0;
  for (const HeldOutNumber& n : numbers)
  {
    const GrayImage scan = composeNumberScan(n.digits, n.scanGap, 0);
    exact += readAngleImage(scan.pixels, scan.width, scan.height).value == n.value;
  }
  const double share = double(exact) / numbers.size();
  std::cout << "held-out numbers as scanned: " << exact << " of " << numbers.size() << " read exactly ("
            << 100.0 * share << "%)\n";
  EXPECT_GE(share, ScanFloor);
}

TEST(HandwrittenAngle, OutOfRangeIsReportedNotClamped)
{
  int named = 0;
  for (int k = 0; k < 10; ++k)
  {
    const AngleReading reading = readHandwrittenAngle(penStrokes(ninetyFive(k)));
    if (reading.text == "95")
    {
      ++named;
      EXPECT_FALSE(reading.value.has_value());
      EXPECT_EQ(reading.problem, "95 is outside 0-90");
    }
    // A value is what was read, never a number changed into 0-90 (a value
    // here is a misread digit).
    if (reading.value)
    {
      EXPECT_LE(*reading.value, 90);
      EXPECT_EQ(std::to_string(*reading.value), reading.text);
    }
  }
  EXPECT_GE(named, 8) << "of 10 held-out 95s";
}

TEST(HandwrittenAngle, NoInkIsUnreadable)
{
  const AngleReading fromStrokes = readHandwrittenAngle({});
  EXPECT_FALSE(fromStrokes.value.has_value());
  EXPECT_NE(fromStrokes.problem.find("no digits read"), std::string::npos);
  const std::vector<unsigned char> white(120 * 80, 255);
  const AngleReading fromImage = readAngleImage(white, 120, 80);
  EXPECT_FALSE(fromImage.value.has_value());
  EXPECT_NE(fromImage.problem.find("no digits read"), std::string::npos);
  EXPECT_TRUE(fromImage.text.empty());
  // Pixels that do not match the size: a problem, not a crash.
  const AngleReading wrongSize = readAngleImage(white, 100, 100);
  EXPECT_FALSE(wrongSize.value.has_value());
  EXPECT_FALSE(wrongSize.problem.empty());
}

TEST(HandwrittenAngle, ReadsTheSameFromSeveralThreads)
{
  const std::vector<HeldOutNumber> numbers = heldOutNumbers(heldOut(), 1);
  std::vector<std::string> serial(numbers.size()), parallel(numbers.size());
  for (size_t i = 0; i < numbers.size(); ++i)
    serial[i] = readHandwrittenAngle(penStrokes(numbers[i])).text;
  std::vector<std::thread> threads;
  for (int t = 0; t < 3; ++t)
    threads.emplace_back([&, t] {
      for (size_t i = t; i < numbers.size(); i += 3)
        parallel[i] = readHandwrittenAngle(penStrokes(numbers[i])).text;
    });
  for (std::thread& thread : threads)
    thread.join();
  EXPECT_EQ(parallel, serial);
}

TEST(HandwrittenAngle, MissingModelIsAClearError)
{
  const std::filesystem::path empty = std::filesystem::path(testing::TempDir()) / "geosketch-no-tessdata";
  std::filesystem::remove_all(empty); // (a model copied in by an earlier run)
  std::filesystem::create_directories(empty);
  // Reading from `folder` fails with an error naming `missing` there.
  auto expectNamed = [](const std::filesystem::path& folder, const std::string& missing)
  {
    const char* before = std::getenv("GEOSKETCH_TESSDATA");
    const std::string previous = before ? before : "";
    ::setenv("GEOSKETCH_TESSDATA", folder.c_str(), 1);
    try
    {
      readHandwrittenAngle({ { Point2(0, 0), Point2(0, 1) } });
      ADD_FAILURE() << "no error without " << missing;
    }
    catch (const std::runtime_error& e)
    {
      EXPECT_NE(std::string(e.what()).find((folder / missing).string()), std::string::npos) << e.what();
    }
    if (before)
      ::setenv("GEOSKETCH_TESSDATA", previous.c_str(), 1);
    else
      ::unsetenv("GEOSKETCH_TESSDATA");
  };
  expectNamed(empty, "digits.traineddata");
  // Tesseract's model without the digit network beside it.
  std::filesystem::copy_file(std::filesystem::path(GEOSKETCH_DATA_DIR) / "tessdata/digits.traineddata", empty / "digits.traineddata",
    std::filesystem::copy_options::overwrite_existing);
  expectNamed(empty, "digits.network");
  // The model found again.
  EXPECT_NO_THROW(readHandwrittenAngle({ { Point2(0, 0), Point2(0, 1) } }));
}
