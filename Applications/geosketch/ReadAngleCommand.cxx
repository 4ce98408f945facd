// `geosketch read-angle IMAGE.png`: the integer read from a handwritten
// angle (cli.md), with the digits model of the `angle` pen's reader. Exit 1
// when nothing in 0-90 can be read (the reason on stderr), 2 when the file
// is missing or not a PNG.
#include "CommandLine.h"

#include "DocumentError.h"
#include "HandwrittenAngle.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

namespace geosketch::cli
{
namespace
{
// The PNG as 8-bit gray, rows from the top: colour by luminance, alpha
// composed on white, 16-bit scaled to 8.
std::vector<unsigned char> readGrayPng(const std::string& path, int& width, int& height)
{
  if (!std::filesystem::is_regular_file(path))
    throw DocumentError(path, "", "no such file");
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str()))
    throw DocumentError(path, "", "not a PNG image");
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  const int components = image->GetNumberOfScalarComponents();
  if (dims[0] < 1 || dims[1] < 1 || components < 1 || !image->GetPointData()->GetScalars())
    throw DocumentError(path, "", "the PNG image cannot be decoded");
  width = dims[0];
  height = dims[1];
  const double range = image->GetScalarType() == VTK_UNSIGNED_SHORT ? 65535.0 : 255.0;
  std::vector<unsigned char> gray(static_cast<size_t>(width) * height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
    {
      auto c = [&](int k) { return image->GetScalarComponentAsDouble(x, y, 0, k) / range; };
      double v = components >= 3 ? 0.299 * c(0) + 0.587 * c(1) + 0.114 * c(2) : c(0);
      const int alpha = components == 2 ? 1 : (components == 4 ? 3 : -1);
      if (alpha >= 0)
        v = v * c(alpha) + (1.0 - c(alpha));
      // VTK's rows run from the bottom.
      gray[static_cast<size_t>(height - 1 - y) * width + x] =
        static_cast<unsigned char>(std::clamp(std::lround(255.0 * v), 0L, 255L));
    }
  return gray;
}
}

void addReadAngleCommand(CLI::App& app, std::function<int()>& run)
{
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("read-angle",
    "The integer (0-90) read from a handwritten angle in a PNG image (dark digits on a light "
    "background); exit 1 with the reason when none can be read.");
  cmd->add_option("IMAGE.png", *path, "the image of the handwritten number")->required();
  cmd->callback(
    [path, &run]()
    {
      run = [path]()
      {
        int width = 0, height = 0;
        const std::vector<unsigned char> gray = readGrayPng(*path, width, height);
        const AngleReading reading = readAngleImage(gray, width, height);
        if (!reading.value)
        {
          std::cerr << "error: " << *path << ": " << reading.problem << "\n";
          return NothingBuilt;
        }
        std::cout << *reading.value << std::endl;
        return Done;
      };
    });
}
}
