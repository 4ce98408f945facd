// The angle model's training lines and its measurements (Scripts/angle-model):
//
//   RenderAngleLines lines SAMPLES.bin FROM TO COUNT SEED PEN_SHARE PREFIX [PNG_COUNT [distort]]
//     numbers 0-99 (one or two digits) made of samples FROM..TO-1 of each
//     digit, PEN_SHARE of them as pen strokes (traced, rendered by
//     renderAngleImage with a random handwriting), the others as the scans
//     are; all normalised as the reader normalises. Writes PREFIX-NNN.tif
//     (multi-page, 500 lines a file) with its LSTM .box, PREFIX.gt.txt (one
//     number a line) and the first PNG_COUNT images as PREFIX-k.png;
//     `distort`: each pen digit under a random smooth distortion first.
//   RenderAngleLines evaluate SAMPLES.bin FROM TO COUNT SEED pen|scan|plain-pen [LANG TESSDATA]
//     reads such numbers (0-90 only) and prints the share read exactly, with
//     the shipped model (readAngleImage) or with Tesseract's model LANG
//     (plain-pen: the default pen and a gap of 2-6, as the held-out
//     evaluation draws its numbers, read from the strokes by
//     readHandwrittenAngle).
//   RenderAngleLines evaluate-heldout ATLAS.png COPIES pen|scan [LANG TESSDATA]
//     the same on the held-out numbers of the kernel test.
//   RenderAngleLines atlas SAMPLES.bin ATLAS.png
//     writes samples 0-499 of each digit as the held-out atlas.
#include "AngleImage.h"
#include "DigitCorpus.h"
#include "HandwrittenAngle.h"

#include <leptonica/allheaders.h>
#include <tesseract/baseapi.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

using namespace geosketch;
using namespace geosketch::angles;

namespace
{
using PixPtr = std::unique_ptr<PIX, void (*)(PIX*)>;

PixPtr toPix(const GrayImage& image)
{
  PixPtr pix(pixCreate(image.width, image.height, 8), [](PIX* p) { pixDestroy(&p); });
  for (int y = 0; y < image.height; ++y)
  {
    for (int x = 0; x < image.width; ++x)
    {
      pixSetPixel(pix.get(), x, y, image.at(x, y));
    }
  }
  return pix;
}

int randomNumber(std::mt19937& random, int maximum)
{
  // One number in five a single digit, as dips below 10 are common.
  if (std::uniform_int_distribution<int>(0, 4)(random) == 0)
  {
    return std::uniform_int_distribution<int>(0, 9)(random);
  }
  return std::uniform_int_distribution<int>(10, maximum)(random);
}

GrayImage makeLine(const DigitSamples& samples, int from, int to, int value, bool pen, std::mt19937& random,
  bool distort = false)
{
  std::vector<const DigitBitmap*> digits;
  const std::string text = std::to_string(value);
  for (char c : text)
  {
    const auto& all = samples[c - '0'];
    const int last = std::min<int>(to, all.size());
    digits.push_back(&all[std::uniform_int_distribution<int>(from, last - 1)(random)]);
  }
  if (pen)
  {
    std::vector<std::vector<Polyline2>> traced;
    for (const DigitBitmap* d : digits)
    {
      traced.push_back(distort ? distortDigit(traceDigit(*d), random) : traceDigit(*d));
    }
    const Handwriting hand = randomHandwriting(random);
    AnglePen anglePen;
    anglePen.width = hand.penWidth;
    return normaliseAngleImage(renderAngleImage(composeNumberStrokes(traced, hand), anglePen));
  }
  const int gap = std::uniform_int_distribution<int>(0, 8)(random);
  const int shift = std::uniform_int_distribution<int>(-2, 2)(random);
  return normaliseAngleImage(composeNumberScan(digits, gap, shift));
}

// Tesseract's own model with the reader's settings (for the stock measurement).
struct StockReader
{
  tesseract::TessBaseAPI api;
  StockReader(const std::string& language, const std::string& tessdata)
  {
    if (api.Init(tessdata.c_str(), language.c_str(), tesseract::OEM_LSTM_ONLY) != 0)
    {
      throw std::runtime_error("cannot load " + language + " from " + tessdata);
    }
    api.SetPageSegMode(tesseract::PSM_RAW_LINE);
    api.SetVariable("tessedit_char_whitelist", "0123456789");
  }
  std::string read(const GrayImage& image)
  {
    api.SetImage(image.pixels.data(), image.width, image.height, 1, image.width);
    api.SetSourceResolution(300);
    std::unique_ptr<char[]> text(api.GetUTF8Text());
    std::string digits;
    for (const char* c = text ? text.get() : ""; *c; ++c)
    {
      if (*c >= '0' && *c <= '9')
      {
        digits += *c;
      }
    }
    return digits;
  }
};

int usage()
{
  std::cerr << "usage: RenderAngleLines lines|evaluate|evaluate-heldout|atlas ... (see the source's header)\n";
  return 2;
}
}

int main(int argc, char** argv)
{
  try
  {
    if (argc < 2)
    {
      return usage();
    }
    const std::string mode = argv[1];
    if (mode == "lines" && argc >= 9)
    {
      const DigitSamples samples = readDigitSamples(argv[2]);
      const int from = std::stoi(argv[3]), to = std::stoi(argv[4]), count = std::stoi(argv[5]);
      std::mt19937 random(std::stoul(argv[6]));
      const double penShare = std::stod(argv[7]);
      const std::string prefix = argv[8];
      const int pngs = argc >= 10 ? std::stoi(argv[9]) : 0;
      const bool distort = argc >= 11 && std::string(argv[10]) == "distort";
      std::ofstream truth(prefix + ".gt.txt");
      std::ofstream box;
      std::string tif;
      for (int i = 0; i < count; ++i)
      {
        const int page = i % 500;
        if (page == 0)
        {
          char name[32];
          std::snprintf(name, sizeof name, "-%03d", i / 500);
          tif = prefix + name + ".tif";
          std::remove(tif.c_str());
          box.close();
          box.open(prefix + name + ".box");
        }
        const int value = randomNumber(random, 99);
        const bool pen = std::uniform_real_distribution<double>(0, 1)(random) < penShare;
        const GrayImage image = makeLine(samples, from, to, value, pen, random, distort);
        PixPtr pix = toPix(image);
        pixWriteTiff(tif.c_str(), pix.get(), IFF_TIFF_ZIP, page == 0 ? "w" : "a");
        const std::string text = std::to_string(value);
        for (char c : text)
        {
          box << c << " 0 0 " << image.width << ' ' << image.height << ' ' << page << '\n';
        }
        box << "\t 0 0 " << image.width << ' ' << image.height << ' ' << page << '\n';
        truth << text << '\n';
        if (i < pngs)
        {
          pixWrite((prefix + "-" + std::to_string(i) + ".png").c_str(), pix.get(), IFF_PNG);
        }
      }
      return 0;
    }
    if ((mode == "evaluate" && (argc == 8 || argc == 10)) || (mode == "evaluate-heldout" && (argc == 5 || argc == 7)))
    {
      const bool heldout = mode == "evaluate-heldout";
      const int extra = heldout ? 5 : 8;
      std::unique_ptr<StockReader> stock;
      if (argc == extra + 2)
      {
        stock = std::make_unique<StockReader>(argv[extra], argv[extra + 1]);
      }
      std::vector<std::pair<int, GrayImage>> lines;
      std::vector<std::vector<Polyline2>> penLines; // (plain-pen: the strokes, read as strokes)
      DigitSamples samples;
      if (heldout)
      {
        samples = readDigitAtlas(argv[2]);
        const bool pen = std::string(argv[4]) == "pen";
        for (const HeldOutNumber& n : heldOutNumbers(samples, std::stoi(argv[3])))
        {
          GrayImage image;
          if (pen)
          {
            std::vector<std::vector<Polyline2>> traced;
            for (const DigitBitmap* d : n.digits)
            {
              traced.push_back(traceDigit(*d));
            }
            image = renderAngleImage(composeNumberStrokes(traced, n.hand));
          }
          else
          {
            image = composeNumberScan(n.digits, n.scanGap, 0);
          }
          lines.emplace_back(n.value, std::move(image));
        }
      }
      else
      {
        samples = readDigitSamples(argv[2]);
        const int from = std::stoi(argv[3]), to = std::stoi(argv[4]), count = std::stoi(argv[5]);
        std::mt19937 random(std::stoul(argv[6]));
        const std::string style = argv[7];
        for (int i = 0; i < count; ++i)
        {
          const int value = i % 91;
          if (style == "plain-pen")
          {
            // The default pen and a gap of 2-6, as the held-out evaluation writes.
            std::vector<std::vector<Polyline2>> traced;
            for (char c : std::to_string(value))
            {
              const auto& all = samples[c - '0'];
              const int last = std::min<int>(to, all.size());
              traced.push_back(traceDigit(all[std::uniform_int_distribution<int>(from, last - 1)(random)]));
            }
            Handwriting hand;
            hand.gap = std::uniform_real_distribution<double>(2.0, 6.0)(random);
            penLines.push_back(composeNumberStrokes(traced, hand));
            lines.emplace_back(value, renderAngleImage(penLines.back()));
          }
          else
          {
            lines.emplace_back(value, makeLine(samples, from, to, value, style == "pen", random));
          }
        }
      }
      int right = 0, wrong = 0; // (wrong: read as another angle, from strokes only)
      std::string misread;
      for (std::size_t k = 0; k < lines.size(); ++k)
      {
        const auto& [value, image] = lines[k];
        std::string text;
        if (!stock && k < penLines.size())
        {
          // (Read exactly: the value, not only the digits; a reading the
          // reader doubts has digits but no value.)
          const AngleReading reading = readHandwrittenAngle(penLines[k]);
          text = reading.value ? reading.text : (reading.text.empty() ? "?" : reading.text) + "(no value)";
          wrong += reading.value.has_value() && *reading.value != value;
        }
        else if (stock)
        {
          text = stock->read(normaliseAngleImage(image));
        }
        else
        {
          text = readAngleImage(image.pixels, image.width, image.height).text;
        }
        right += text == std::to_string(value);
        if (text != std::to_string(value) && misread.size() < 600)
        {
          misread += std::to_string(value) + "->" + (text.empty() ? "?" : text) + " ";
        }
      }
      std::cerr << "misread: " << misread << '\n';
      std::cout << right << " of " << lines.size() << " read exactly ("
                << 100.0 * right / std::max<size_t>(lines.size(), 1) << "%)";
      if (!penLines.empty())
      {
        std::cout << ", " << wrong << " read as another angle";
      }
      std::cout << '\n';
      return 0;
    }
    if (mode == "atlas" && argc == 4)
    {
      const DigitSamples samples = readDigitSamples(argv[2]);
      GrayImage atlas;
      atlas.width = 50 * kDigitSize;
      atlas.height = 100 * kDigitSize;
      atlas.pixels.assign(static_cast<size_t>(atlas.width) * atlas.height, 255);
      for (int d = 0; d < 10; ++d)
      {
        for (int i = 0; i < 500; ++i)
        {
          const int x0 = (i % 50) * kDigitSize, y0 = (10 * d + i / 50) * kDigitSize;
          for (int y = 0; y < kDigitSize; ++y)
          {
            for (int x = 0; x < kDigitSize; ++x)
            {
              atlas.pixels[static_cast<size_t>(y0 + y) * atlas.width + x0 + x] =
                255 - samples[d][i][y * kDigitSize + x];
            }
          }
        }
      }
      PixPtr pix = toPix(atlas);
      if (pixWrite(argv[3], pix.get(), IFF_PNG) != 0)
      {
        throw std::runtime_error(std::string(argv[3]) + ": cannot be written");
      }
      return 0;
    }
    return usage();
  }
  catch (const std::exception& e)
  {
    std::cerr << "RenderAngleLines: " << e.what() << '\n';
    return 1;
  }
}
