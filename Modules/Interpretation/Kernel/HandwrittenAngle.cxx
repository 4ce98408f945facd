#include "HandwrittenAngle.h"

#include "AngleImage.h"
#include "DigitNetwork.h"

#include <tesseract/baseapi.h>
#include <tesseract/resultiterator.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace geosketch
{
namespace
{
namespace fs = std::filesystem;
constexpr const char* kModel = "digits";
// The probability (the network's and Tesseract's together) below which a
// digit needs Tesseract's agreement. On 2,002 numbers of the validation
// split: read exactly 93.1%, another angle 3.9%; without the rule 94.7% and
// 5.2%.
constexpr float kSure = 0.7f;
// Tesseract's opinion of a digit weighs as its probabilities to this power
// (0.3 and 0.7 read fewer of the validation numbers; 0 is the network alone,
// 91.8%), each digit keeping at least kTesseractFloor before normalising.
constexpr float kTesseractWeight = 0.5f;
constexpr float kTesseractFloor = 0.01f;

// The folder that holds digits.traineddata, or an error naming where it looked.
fs::path modelFolder()
{
  const std::string file = std::string(kModel) + ".traineddata";
  if (const char* env = std::getenv("GEOSKETCH_TESSDATA"); env && *env)
  {
    const fs::path folder(env);
    if (!fs::is_regular_file(folder / file))
    {
      throw std::runtime_error("the digits model " + (folder / file).string() +
        " (from GEOSKETCH_TESSDATA) does not exist");
    }
    return folder;
  }
  std::vector<fs::path> candidates;
#ifdef GEOSKETCH_TESSDATA_DIR
  candidates.emplace_back(GEOSKETCH_TESSDATA_DIR);
#endif
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (!error)
  {
    candidates.push_back(executable.parent_path().parent_path() / "share" / "geosketch" / "tessdata");
  }
  std::string looked;
  for (const fs::path& folder : candidates)
  {
    if (fs::is_regular_file(folder / file))
    {
      return folder;
    }
    looked += (looked.empty() ? "" : ", ") + (folder / file).string();
  }
  throw std::runtime_error("the digits model " + file + " was not found (looked at " + looked +
    "; set GEOSKETCH_TESSDATA to the folder that holds it)");
}

// One Tesseract engine per thread, made again when the model's folder changes.
struct Engine
{
  fs::path folder;
  std::unique_ptr<tesseract::TessBaseAPI> api;
};

tesseract::TessBaseAPI& engine()
{
  thread_local Engine current;
  const fs::path folder = modelFolder();
  if (!current.api || current.folder != folder)
  {
    auto api = std::make_unique<tesseract::TessBaseAPI>();
    std::vector<std::string> names{ "load_system_dawg", "load_freq_dawg", "debug_file" };
    std::vector<std::string> values{ "0", "0", "/dev/null" };
    if (api->Init(folder.string().c_str(), kModel, tesseract::OEM_LSTM_ONLY, nullptr, 0, &names, &values,
          false) != 0)
    {
      throw std::runtime_error("the digits model " + (folder / (std::string(kModel) + ".traineddata")).string() +
        " cannot be loaded by Tesseract");
    }
    api->SetPageSegMode(tesseract::PSM_RAW_LINE);
    api->SetVariable("tessedit_char_whitelist", "0123456789");
    current.api = std::move(api);
    current.folder = folder;
  }
  return *current.api;
}

// The second opinion, read once per model folder (shared: it is only read).
const std::vector<DigitNetwork>& networks()
{
  static std::mutex lock;
  static std::map<fs::path, std::unique_ptr<const std::vector<DigitNetwork>>> loaded;
  const fs::path folder = modelFolder();
  std::lock_guard<std::mutex> hold(lock);
  std::unique_ptr<const std::vector<DigitNetwork>>& n = loaded[folder];
  if (!n)
  {
    const fs::path file = folder / (std::string(kModel) + ".network");
    if (!fs::is_regular_file(file))
      throw std::runtime_error("the digits network " + file.string() + " (beside the Tesseract model) does not exist");
    n = std::make_unique<const std::vector<DigitNetwork>>(DigitNetwork::read(file.string()));
  }
  return *n;
}

// The strokes of each digit, left to right: strokes whose horizontal
// extents overlap (or nearly touch: within 1/20 of the ink's height) belong
// to one digit.
std::vector<std::vector<Polyline2>> digitsOf(const std::vector<Polyline2>& strokes)
{
  struct Extent
  {
    double lo, hi;
    std::size_t stroke;
  };
  std::vector<Extent> extents;
  double ymin = std::numeric_limits<double>::infinity(), ymax = -ymin;
  for (std::size_t i = 0; i < strokes.size(); ++i)
  {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Point2& p : strokes[i])
      if (std::isfinite(p.x()) && std::isfinite(p.y()))
      {
        lo = std::min(lo, p.x());
        hi = std::max(hi, p.x());
        ymin = std::min(ymin, p.y());
        ymax = std::max(ymax, p.y());
      }
    if (lo <= hi)
      extents.push_back({ lo, hi, i });
  }
  std::sort(extents.begin(), extents.end(), [](const Extent& a, const Extent& b) { return a.lo < b.lo; });
  const double touch = 0.05 * (ymax - ymin);
  std::vector<std::vector<Polyline2>> digits;
  double right = -std::numeric_limits<double>::infinity(); // of the digit so far
  for (const Extent& e : extents)
  {
    if (digits.empty() || e.lo > right + touch)
      digits.emplace_back();
    digits.back().push_back(strokes[e.stroke]);
    right = std::max(right, e.hi);
  }
  return digits;
}

// Tesseract's reading of a line, with each digit's probabilities.
struct LineReading
{
  AngleReading reading;
  std::vector<std::array<float, 10>> digits; // per digit read, the ten digits' probabilities
};

// `withDigits`: each digit's alternatives with their probabilities too
// (the LSTM's outputs over the symbol's time steps, lstm_choice_mode 2),
// for the digit network to weigh; an image read alone does without them.
LineReading readLine(const GrayImage& image, bool withDigits)
{
  LineReading line;
  AngleReading& reading = line.reading;
  tesseract::TessBaseAPI& api = engine();
  if (!hasInk(image))
  {
    reading.problem = "no digits read (the image has no ink)";
    return line;
  }
  api.SetVariable("lstm_choice_mode", withDigits ? "2" : "0");
  api.SetImage(image.pixels.data(), image.width, image.height, 1, image.width);
  api.SetSourceResolution(300);
  std::unique_ptr<char[]> text(api.GetUTF8Text());
  reading.confidence = std::max(0, api.MeanTextConf());
  std::unique_ptr<tesseract::ResultIterator> symbol{ withDigits ? api.GetIterator() : nullptr };
  if (symbol)
  {
    do
    {
      std::unique_ptr<char[]> best(symbol->GetUTF8Text(tesseract::RIL_SYMBOL));
      if (!best || !std::isdigit(static_cast<unsigned char>(best[0])))
        continue;
      // Every digit keeps a little probability, so that one Tesseract did
      // not consider is not ruled out by it.
      std::array<float, 10> p;
      p.fill(kTesseractFloor);
      tesseract::ChoiceIterator choice(*symbol);
      do
      {
        const char* c = choice.GetUTF8Text();
        if (c && std::isdigit(static_cast<unsigned char>(c[0])) && c[1] == 0)
          p[static_cast<std::size_t>(c[0] - '0')] += std::max(0.0f, choice.Confidence());
      } while (choice.Next());
      float sum = 0;
      for (float v : p)
        sum += v;
      for (float& v : p)
        v /= sum;
      line.digits.push_back(p);
    } while (symbol->Next(tesseract::RIL_SYMBOL));
  }
  api.Clear();
  for (const char* c = text ? text.get() : ""; *c; ++c)
  {
    if (std::isdigit(static_cast<unsigned char>(*c)))
    {
      reading.text += *c;
    }
  }
  if (line.digits.size() != reading.text.size())
    line.digits.clear(); // (not one to one with the text: not used)
  if (reading.text.empty())
  {
    reading.problem = "no digits read";
    return line;
  }
  if (reading.text.size() > 3 || std::stoi(reading.text) > 90)
  {
    reading.problem = reading.text + " is outside 0-90";
    return line;
  }
  reading.value = std::stoi(reading.text);
  return line;
}

AngleReading readNormalised(const GrayImage& image)
{
  return readLine(image, false).reading;
}
}

AngleReading readHandwrittenAngle(const std::vector<Polyline2>& strokes)
{
  const LineReading tesseractLine = readLine(normaliseAngleImage(renderAngleImage(strokes)), true);
  const AngleReading& line = tesseractLine.reading;
  // Where the pen wrote one or two digits apart, the network reads each
  // (the mean of its ensemble's probabilities), weighed with Tesseract's
  // probabilities for the digit at that place; Tesseract's line reading
  // stands where the pen did not.
  const std::vector<std::vector<Polyline2>> digits = digitsOf(strokes);
  if (digits.empty() || digits.size() > 2)
    return line;
  const std::vector<DigitNetwork>& ensemble = networks();
  AngleReading reading;
  double least = 1.0;
  bool doubt = false;
  for (std::size_t k = 0; k < digits.size(); ++k)
  {
    const DigitInput input = digitInput(digits[k]);
    std::array<float, 10> p{};
    for (const DigitNetwork& network : ensemble)
    {
      const std::array<float, 10> q = network.classify(input);
      for (std::size_t d = 0; d < 10; ++d)
        p[d] += q[d] / static_cast<float>(ensemble.size());
    }
    if (tesseractLine.digits.size() == digits.size())
    {
      // Where Tesseract read as many digits, the two opinions together: the
      // network's probabilities times Tesseract's to a power, normalised.
      const std::array<float, 10>& t = tesseractLine.digits[k];
      float sum = 0;
      for (std::size_t d = 0; d < 10; ++d)
        sum += (p[d] = p[d] * std::pow(t[d], kTesseractWeight));
      for (float& v : p)
        v /= sum;
    }
    const auto best = static_cast<std::size_t>(std::max_element(p.begin(), p.end()) - p.begin());
    const char digit = static_cast<char>('0' + best);
    reading.text += digit;
    least = std::min(least, static_cast<double>(p[best]));
    // A digit not sure even so stands only where Tesseract's own reading
    // has it too: a wrong dip taken silently is worse than one not read.
    doubt = doubt || (p[best] < kSure && (line.text.size() != digits.size() || line.text[k] != digit));
  }
  reading.confidence = 100.0 * least;
  if (doubt)
  {
    reading.problem = "the digits are uncertain (" + reading.text + " read, " +
      (line.text.empty() ? std::string("nothing") : line.text) + " by Tesseract)";
    return reading;
  }
  const int value = std::stoi(reading.text);
  if (value > 90)
  {
    reading.problem = reading.text + " is outside 0-90";
    return reading;
  }
  reading.value = value;
  return reading;
}

AngleReading readAngleImage(const std::vector<unsigned char>& gray, int width, int height)
{
  if (width <= 0 || height <= 0 || gray.size() != static_cast<size_t>(width) * height)
  {
    AngleReading reading;
    reading.problem = "the image is not " + std::to_string(width) + " x " + std::to_string(height) +
      " pixels of 8-bit gray (" + std::to_string(gray.size()) + " bytes)";
    return reading;
  }
  GrayImage image;
  image.width = width;
  image.height = height;
  image.pixels = gray;
  return readNormalised(normaliseAngleImage(image));
}
}
