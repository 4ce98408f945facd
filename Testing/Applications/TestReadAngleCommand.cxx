// `geosketch read-angle IMAGE.png` as a user runs it: the integer on stdout;
// exit 1 with the reason when nothing in 0-90 is read; exit 2 for a missing
// or non-PNG file (named). The images: held-out MNIST numbers
// (Testing/Data/mnist-heldout.png, never trained on) drawn with the pen and
// written as PNG files, gray and RGB.
#include "CliRun.h"

#include "AngleImage.h"
#include "DigitCorpus.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>

using namespace geosketch;
using namespace geosketch::angles;
using namespace geosketch::clitest;

namespace
{
const DigitSamples& heldOut()
{
  static const DigitSamples atlas = readDigitAtlas(GEOSKETCH_TESTING_DATA_DIR "/mnist-heldout.png");
  return atlas;
}

GrayImage penImage(int value, int k)
{
  std::vector<std::vector<Polyline2>> traced;
  const std::string text = std::to_string(value);
  for (size_t i = 0; i < text.size(); ++i)
    traced.push_back(traceDigit(heldOut()[text[i] - '0'][(37 * k + 101 * i + value) % 500]));
  return renderAngleImage(composeNumberStrokes(traced, Handwriting{}));
}

// The image as a PNG (gray, or RGB with the ink in dark blue on cream).
std::string writePng(const std::string& name, const GrayImage& image, bool rgb = false)
{
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, rgb ? 3 : 1);
  auto* out = static_cast<unsigned char*>(data->GetScalarPointer());
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
    {
      const unsigned char v = image.at(x, image.height - 1 - y); // VTK's rows from the bottom
      unsigned char* p = out + (static_cast<size_t>(y) * image.width + x) * (rgb ? 3 : 1);
      if (rgb)
      {
        const double ink = 1.0 - v / 255.0;
        p[0] = static_cast<unsigned char>(250 - ink * 230);
        p[1] = static_cast<unsigned char>(245 - ink * 215);
        p[2] = static_cast<unsigned char>(225 - ink * 105);
      }
      else
        p[0] = v;
    }
  const std::string path = tempPath(name);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(data);
  writer->Write();
  return path;
}
}

TEST(ReadAngleCommand, HelpExitsZero)
{
  const Outcome r = run("read-angle --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("IMAGE.png"), std::string::npos);
}

TEST(ReadAngleCommand, PrintsTheAngleOfHandwrittenNumbers)
{
  // 20 held-out numbers, gray and colour: the integer alone on stdout.
  int exact = 0, total = 0;
  for (int k = 0; k < 10; ++k)
    for (bool rgb : { false, true })
    {
      const int value = (17 * k + 5) % 91;
      const std::string png = writePng("angle-" + std::to_string(k) + (rgb ? "-rgb" : "") + ".png",
        penImage(value, k), rgb);
      const Outcome r = run("read-angle " + png);
      ++total;
      if (r.code == 0)
      {
        exact += r.out == std::to_string(value) + "\n";
        EXPECT_TRUE(r.err.empty()) << r.err;
        const int read = std::stoi(r.out);
        EXPECT_GE(read, 0);
        EXPECT_LE(read, 90);
      }
      else
      {
        EXPECT_EQ(r.code, 1);
        EXPECT_TRUE(r.out.empty());
        EXPECT_NE(r.err.find(png), std::string::npos) << r.err;
      }
    }
  EXPECT_GE(exact, total - 2) << exact << " of " << total << " read exactly";
}

TEST(ReadAngleCommand, OutOfRangeAndBlankExitOne)
{
  int named = 0;
  for (int k = 0; k < 5; ++k)
  {
    const Outcome r = run("read-angle " + writePng("ninety-five-" + std::to_string(k) + ".png", penImage(95, k)));
    // Never clamped: a 95 read as 95 is exit 1 naming it (a value printed
    // is a misread of a digit, which the kernel test counts).
    if (r.err.find("95 is outside 0-90") != std::string::npos)
    {
      ++named;
      EXPECT_EQ(r.code, 1);
      EXPECT_TRUE(r.out.empty());
    }
  }
  EXPECT_GE(named, 3) << "of 5 held-out 95s reported as outside 0-90";
  GrayImage blank;
  blank.width = 90;
  blank.height = 60;
  blank.pixels.assign(90 * 60, 255);
  const std::string png = writePng("blank.png", blank);
  const Outcome r = run("read-angle " + png);
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find(png + ": no digits read"), std::string::npos) << r.err;
}

TEST(ReadAngleCommand, MissingOrNonPngFileExitsTwo)
{
  const std::string missing = tempPath("no-such-angle.png");
  const Outcome a = run("read-angle " + missing);
  EXPECT_EQ(a.code, 2);
  EXPECT_NE(a.err.find(missing), std::string::npos) << a.err;
  EXPECT_NE(a.err.find("no such file"), std::string::npos) << a.err;
  const std::string text = writeTemp("not-a-png.png", "37\n");
  const Outcome b = run("read-angle " + text);
  EXPECT_EQ(b.code, 2);
  EXPECT_NE(b.err.find(text), std::string::npos) << b.err;
  EXPECT_NE(b.err.find("not a PNG image"), std::string::npos) << b.err;
  const Outcome c = run("read-angle");
  EXPECT_EQ(c.code, 2);
}

TEST(ReadAngleCommand, MissingModelNamesWhereItLooked)
{
  const std::string png = writePng("model-angle.png", penImage(45, 0));
  const Outcome r = run("read-angle " + png, "GEOSKETCH_TESSDATA=/nonexistent/tessdata ");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("/nonexistent/tessdata/digits.traineddata"), std::string::npos) << r.err;
}
