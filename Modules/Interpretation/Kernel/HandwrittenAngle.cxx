#include "HandwrittenAngle.h"

#include "AngleImage.h"

#include <tesseract/baseapi.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace geosketch
{
namespace
{
namespace fs = std::filesystem;
constexpr const char* kModel = "digits";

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

AngleReading readNormalised(const GrayImage& image)
{
  AngleReading reading;
  tesseract::TessBaseAPI& api = engine();
  if (!hasInk(image))
  {
    reading.problem = "no digits read (the image has no ink)";
    return reading;
  }
  api.SetImage(image.pixels.data(), image.width, image.height, 1, image.width);
  api.SetSourceResolution(300);
  std::unique_ptr<char[]> text(api.GetUTF8Text());
  reading.confidence = std::max(0, api.MeanTextConf());
  api.Clear();
  for (const char* c = text ? text.get() : ""; *c; ++c)
  {
    if (std::isdigit(static_cast<unsigned char>(*c)))
    {
      reading.text += *c;
    }
  }
  if (reading.text.empty())
  {
    reading.problem = "no digits read";
    return reading;
  }
  if (reading.text.size() > 3 || std::stoi(reading.text) > 90)
  {
    reading.problem = reading.text + " is outside 0-90";
    return reading;
  }
  reading.value = std::stoi(reading.text);
  return reading;
}
}

AngleReading readHandwrittenAngle(const std::vector<Polyline2>& strokes)
{
  return readNormalised(normaliseAngleImage(renderAngleImage(strokes)));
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
