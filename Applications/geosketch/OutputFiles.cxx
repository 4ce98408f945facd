#include "OutputFiles.h"

#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLMultiBlockDataWriter.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace geosketch::cli
{
std::string extensionOf(const std::string& path)
{
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return "";
  return path.substr(dot);
}

/// A VTK XML multiblock (OUT.vtm and its folder OUT/) written into a
/// temporary folder beside it and moved into place.
void writeMultiBlock(vtkMultiBlockDataSet* blocks, const std::string& path)
{
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  const std::string stem = target.stem().string();
  const fs::path temporary = folder / (".geosketch-" + stem + "-" + std::to_string(getpid()));
  std::error_code ec;
  fs::remove_all(temporary, ec);
  fs::create_directories(temporary);
  vtkNew<vtkXMLMultiBlockDataWriter> writer;
  writer->SetInputData(blocks);
  writer->SetFileName((temporary / target.filename()).string().c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  // LZ4: several times faster than zlib for files a third larger; VTK and
  // ParaView (5.5 and later) read it.
  writer->SetCompressorTypeToLZ4();
  const int ok = writer->Write();
  if (!ok || writer->GetErrorCode() != 0)
  {
    fs::remove_all(temporary, ec);
    throw std::runtime_error(path + ": cannot be written");
  }
  // The pieces' folder first, then the file that refers to it.
  const fs::path pieces = folder / stem;
  if (fs::exists(temporary / stem))
  {
    fs::remove_all(pieces, ec);
    fs::rename(temporary / stem, pieces);
  }
  fs::rename(temporary / target.filename(), target);
  fs::remove_all(temporary, ec);
}

void writeWindowPng(vtkRenderWindow* window, const std::string& path)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  const std::string temporary = path + ".tmp-" + std::to_string(getpid()) + ".png";
  writer->SetFileName(temporary.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": cannot be written");
  }
  std::filesystem::rename(temporary, path);
}

void writeFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files)
{
  std::vector<std::string> temporaries;
  auto cleanUp = [&]() {
    for (const std::string& t : temporaries)
      std::remove(t.c_str());
  };
  for (const auto& [path, contents] : files)
  {
    const std::string temporary = path + ".tmp-" + std::to_string(getpid());
    temporaries.push_back(temporary);
    std::ofstream out(temporary, std::ios::binary);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out)
    {
      cleanUp();
      throw std::runtime_error(path + ": cannot be written");
    }
  }
  for (std::size_t i = 0; i < files.size(); ++i)
    std::filesystem::rename(temporaries[i], files[i].first);
}
}
