// Writing outputs the way cli.md asks: to a temporary name beside the target,
// then renamed, so a failed run leaves no partial file.
#pragma once

#include <string>
#include <vector>

class vtkMultiBlockDataSet;
class vtkRenderWindow;

namespace geosketch::cli
{
/// ".vtm" of "out/model.vtm"; "" without an extension.
std::string extensionOf(const std::string& path);

/// A VTK XML multiblock (OUT.vtm and its folder OUT/) written into a
/// temporary folder beside it and moved into place.
void writeMultiBlock(vtkMultiBlockDataSet* blocks, const std::string& path);

/// The window's picture as a PNG file (written to a temporary name, renamed).
void writeWindowPng(vtkRenderWindow* window, const std::string& path);

/// Several files (path, contents) written to temporary names first and
/// renamed only when all are written; the last is renamed last.
void writeFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files);
}
