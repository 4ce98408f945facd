#include "RockSolidFiles.h"

#include "OutputFiles.h"
#include "RockSolidVtpFile.h"

#include "DocumentError.h"
#include "RockColors.h"
#include "SurfaceFiles.h"
#include "TextFile.h"

#include "vtkCellArray.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include "ModelLegend.h"
#include "RockSolidBlocks.h"
#include "RockSolids.h"

#include <condition_variable>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <vector>

namespace geosketch::cli
{
namespace
{
/// The points of `set` into `points`, and its cells of N points (of
/// `cells`) into `out`.
template <std::size_t N, class Points, class Cells>
void copyCells(vtkPointSet* set, vtkCellArray* cells, Points& points, Cells& out)
{
  points.resize(static_cast<std::size_t>(set->GetNumberOfPoints()));
  for (vtkIdType p = 0; p < set->GetNumberOfPoints(); ++p)
    set->GetPoint(p, points[static_cast<std::size_t>(p)].data());
  vtkIdType n;
  const vtkIdType* ids;
  for (cells->InitTraversal(); cells->GetNextCell(n, ids);)
    if (n == static_cast<vtkIdType>(N))
    {
      std::array<std::int64_t, N> cell;
      std::copy(ids, ids + N, cell.begin());
      out.push_back(cell);
    }
}

/// An OBJ with its rocks' colours in an MTL beside it (MODEL.obj and
/// MODEL.mtl), both written or neither.
void writeObjFiles(const std::string& path, const std::vector<NamedSurface>& surfaces)
{
  const std::filesystem::path target(path);
  const std::string mtl = target.stem().string() + ".mtl";
  writeFilesAtomically({ { (target.parent_path() / mtl).string(), formatObjMaterials(surfaces) },
    { path, formatObj(surfaces, mtl) } });
}

/// A block's rock colour (field data `Color`, the model's legend).
Rgb colorOf(vtkDataSet* block)
{
  Rgb rgb{ { 0.5, 0.5, 0.5 } };
  if (vtkDataArray* color = block->GetFieldData()->GetArray("Color"))
    if (color->GetNumberOfComponents() == 3 && color->GetNumberOfTuples() > 0)
      for (int c = 0; c < 3; ++c)
        rgb[static_cast<std::size_t>(c)] = color->GetComponent(0, c);
  return rgb;
}

/// The solids of a vtkSeriesCSG output as kernel meshes with names and colours.
std::vector<TriangleMesh> meshesOf(vtkMultiBlockDataSet* blocks, std::vector<std::string>& names, std::vector<Rgb>& colors)
{
  std::vector<TriangleMesh> meshes;
  for (unsigned int b = 0; b < blocks->GetNumberOfBlocks(); ++b)
  {
    auto* surface = vtkPolyData::SafeDownCast(blocks->GetBlock(b));
    if (!surface)
      continue;
    names.push_back(blocks->GetMetaData(b)->Get(vtkCompositeDataSet::NAME()));
    colors.push_back(colorOf(surface));
    TriangleMesh mesh;
    copyCells<3>(surface, surface->GetPolys(), mesh.points, mesh.triangles);
    meshes.push_back(std::move(mesh));
  }
  return meshes;
}

/// The tetrahedral solids of a vtkSeriesCSG output (its vtkUnstructuredGrid
/// blocks, all VTK_TETRA), named by their rock.
std::vector<TetrahedralMesh> solidsOf(vtkMultiBlockDataSet* blocks, std::vector<std::string>& names, std::vector<Rgb>& colors)
{
  std::vector<TetrahedralMesh> solids;
  for (unsigned int b = 0; b < blocks->GetNumberOfBlocks(); ++b)
  {
    auto* grid = vtkUnstructuredGrid::SafeDownCast(blocks->GetBlock(b));
    if (!grid)
      continue;
    std::string name = blocks->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
    const std::string suffix = " (volume)";
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      name.resize(name.size() - suffix.size());
    names.push_back(name);
    colors.push_back(colorOf(grid));
    TetrahedralMesh mesh;
    copyCells<4>(grid, grid->GetCells(), mesh.points, mesh.tetrahedra);
    solids.push_back(std::move(mesh));
  }
  return solids;
}

}

void writeRockSolids(vtkMultiBlockDataSet* blocks, const std::string& path)
{
  const std::string ext = extensionOf(path);
  if (ext != ".vtm" && ext != ".ts" && ext != ".obj")
    throw DocumentError(path, "", "the output must end in .vtm, .ts or .obj");
  // (The output's folder made if need be, whatever the format, as build does.)
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::error_code made;
  if (!folder.empty())
    std::filesystem::create_directories(folder, made);
  if (ext == ".vtm")
  {
    writeMultiBlock(blocks, path);
    return;
  }
  if (ext != ".ts" && ext != ".obj")
    throw DocumentError(path, "", "the output must end in .vtm, .ts or .obj");
  std::vector<std::string> names;
  std::vector<Rgb> colors;
  const std::vector<TriangleMesh> meshes = meshesOf(blocks, names, colors);
  std::vector<NamedSurface> surfaces;
  for (std::size_t k = 0; k < meshes.size(); ++k)
    surfaces.push_back({ names[k], colors[k], &meshes[k] });
  if (ext == ".obj")
  {
    writeObjFiles(path, surfaces);
    return;
  }
  std::vector<std::string> solidNames;
  std::vector<Rgb> solidColors;
  const std::vector<TetrahedralMesh> volumes = solidsOf(blocks, solidNames, solidColors);
  std::vector<NamedSolid> solids;
  for (std::size_t k = 0; k < volumes.size(); ++k)
    solids.push_back({ solidNames[k], solidColors[k], &volumes[k] });
  writeTextFileAtomically(path, formatGocad(surfaces, solids));
}

struct RockSolidsWriter::Internals
{
  std::filesystem::path target, folder, temporary;
  std::string stem, extension;
  const std::vector<LegendRock>* legend = nullptr;
  bool volumes = false;
  std::mutex mutex;
  std::map<int, bool> written;            // .vtm: rock -> with a volume
  std::map<int, RockSolid> surfaces;      // .ts, .obj: the surfaces
  std::map<int, TetrahedralMesh> solids;  // .ts: the volumes
  bool finished = false;

  // .vtm: the rock being written on the writer's thread (one at a time).
  struct Piece
  {
    RockSolid solid;
    std::optional<TetrahedralMesh> volume;
  };
  std::thread writing;
  std::condition_variable changed;
  std::optional<Piece> next; // handed over, not yet taken (under mutex)
  bool busy = false;         // a piece taken and being written (under mutex)
  bool closing = false;      // no more pieces (under mutex)
  std::exception_ptr failure; // what writing a piece threw (under mutex)

  void write(Piece& piece);
  void writeAll();
  /// Waits until every piece handed over is written, and stops the thread.
  void close();
};

namespace
{
/// A block written to one VTK XML file as vtkXMLMultiBlockDataWriter writes its pieces.
template <class Writer, class Data>
void writePiece(Data* data, const std::filesystem::path& file)
{
  vtkNew<Writer> writer;
  writer->SetInputData(data);
  writer->SetFileName(file.string().c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToLZ4();
  if (!writer->Write() || writer->GetErrorCode() != 0)
    throw std::runtime_error(file.string() + ": cannot be written");
}
}

RockSolidsWriter::RockSolidsWriter(const std::string& path, const std::vector<LegendRock>& legend, bool volumes)
  : Internal(new Internals)
{
  namespace fs = std::filesystem;
  Internals& d = *Internal;
  d.target = fs::path(path);
  d.folder = d.target.parent_path().empty() ? fs::path(".") : d.target.parent_path();
  d.stem = d.target.stem().string();
  d.extension = extensionOf(path);
  d.legend = &legend;
  d.volumes = volumes;
  if (d.extension != ".vtm" && d.extension != ".ts" && d.extension != ".obj")
    throw DocumentError(path, "", "the output must end in .vtm, .ts or .obj");
  // (The output's folder made if need be, whatever the format.)
  std::error_code made;
  fs::create_directories(d.folder, made);
  if (d.extension == ".vtm")
  {
    d.temporary = d.folder / (".geosketch-" + d.stem + "-" + std::to_string(getpid()));
    std::error_code ec;
    fs::remove_all(d.temporary, ec);
    fs::create_directories(d.temporary / d.stem);
  }
}

RockSolidsWriter::~RockSolidsWriter()
{
  Internal->close(); // (a rock being written finishes first)
  std::error_code ec;
  if (!Internal->temporary.empty())
    std::filesystem::remove_all(Internal->temporary, ec);
}

void RockSolidsWriter::Internals::write(Piece& piece)
{
  // (Its blocks made, the kernel's mesh let go, the blocks written and let
  // go: one rock's blocks in memory.)
  // (The surface written from the kernel's mesh, the file VTK's writer
  // writes: RockSolidVtpFile.h.)
  const LegendRock& rock = legend->at(static_cast<std::size_t>(piece.solid.rock));
  const int r = piece.solid.rock;
  const std::filesystem::path surfaceFile = temporary / stem / (stem + "_r" + std::to_string(r) + ".vtp");
  vtkSmartPointer<vtkPolyData> surface;
  if (!writeRockSolidVtp(piece.solid, rock, surfaceFile))
    surface = rockSolidBlock(piece.solid, rock);
  vtkSmartPointer<vtkUnstructuredGrid> grid = piece.volume ? rockVolumeBlock(*piece.volume, rock) : nullptr;
  piece = Piece();
  if (surface)
    writePiece<vtkXMLPolyDataWriter>(surface.Get(), surfaceFile);
  if (grid)
    writePiece<vtkXMLUnstructuredGridWriter>(grid.Get(), temporary / stem / (stem + "_v" + std::to_string(r) + ".vtu"));
  const std::lock_guard<std::mutex> lock(mutex);
  written[r] = grid != nullptr;
}

void RockSolidsWriter::Internals::writeAll()
{
  std::unique_lock<std::mutex> lock(mutex);
  for (;;)
  {
    changed.wait(lock, [&] { return next.has_value() || closing; });
    if (!next)
      return; // closing, and nothing left
    Piece piece = std::move(*next);
    next.reset();
    busy = true;
    lock.unlock();
    std::exception_ptr thrown;
    try
    {
      if (!failure)
        write(piece);
    }
    catch (...)
    {
      thrown = std::current_exception();
    }
    lock.lock();
    if (thrown && !failure)
      failure = thrown;
    busy = false;
    changed.notify_all();
  }
}

void RockSolidsWriter::Internals::close()
{
  {
    const std::lock_guard<std::mutex> lock(mutex);
    closing = true;
  }
  changed.notify_all();
  if (writing.joinable())
    writing.join();
}

void RockSolidsWriter::add(RockSolid&& solid, const TetrahedralMesh* volume)
{
  Internals& d = *Internal;
  (void)d.legend->at(static_cast<std::size_t>(solid.rock)); // (a rock of the legend)
  if (d.extension != ".vtm")
  {
    const std::lock_guard<std::mutex> lock(d.mutex);
    if (volume)
      d.solids.emplace(solid.rock, *volume);
    const int r = solid.rock;
    d.surfaces.emplace(r, std::move(solid));
    return;
  }
  std::unique_lock<std::mutex> lock(d.mutex);
  if (d.closing)
    throw std::logic_error("RockSolidsWriter: a rock added after finish()");
  // (The rock before written first: one rock in the writer's hands.)
  d.changed.wait(lock, [&] { return !d.next && !d.busy; });
  if (d.failure)
    std::rethrow_exception(d.failure);
  Internals::Piece piece;
  piece.solid = std::move(solid);
  if (volume)
    piece.volume = *volume;
  d.next = std::move(piece);
  if (!d.writing.joinable())
    d.writing = std::thread([&d] { d.writeAll(); });
  lock.unlock();
  d.changed.notify_all();
}

void RockSolidsWriter::finish()
{
  namespace fs = std::filesystem;
  Internals& d = *Internal;
  if (d.extension != ".vtm")
  {
    std::vector<NamedSurface> surfaces;
    std::vector<NamedSolid> solids;
    for (const auto& [r, solid] : d.surfaces)
    {
      const LegendRock& rock = d.legend->at(static_cast<std::size_t>(r));
      surfaces.push_back({ rock.name, rock.color, &solid.mesh });
    }
    for (const auto& [r, volume] : d.solids)
    {
      const LegendRock& rock = d.legend->at(static_cast<std::size_t>(r));
      solids.push_back({ rock.name, rock.color, &volume });
    }
    if (d.extension == ".obj")
      writeObjFiles(d.target.string(), surfaces);
    else
      writeTextFileAtomically(d.target.string(), formatGocad(surfaces, solids));
    d.finished = true;
    return;
  }
  // Every rock written (or what writing one threw).
  d.close();
  if (d.failure)
    std::rethrow_exception(d.failure);
  // The blocks in the model's rock order, numbered as vtkXMLMultiBlockDataWriter
  // numbers them: the surfaces, then the volumes.
  const std::size_t n = d.written.size();
  std::string index = "<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\" byte_order=\"LittleEndian\" "
                      "header_type=\"UInt32\" compressor=\"vtkLZ4DataCompressor\">\n  <vtkMultiBlockDataSet>\n";
  auto escaped = [](const std::string& text)
  {
    std::string out;
    for (char c : text)
      out += c == '&' ? std::string("&amp;") : c == '<' ? std::string("&lt;") : c == '>' ? std::string("&gt;") : c == '"' ? std::string("&quot;") : std::string(1, c);
    return out;
  };
  std::size_t k = 0;
  const fs::path pieces = d.temporary / d.stem;
  for (const auto& [r, hasVolume] : d.written)
  {
    const std::string name = d.legend->at(static_cast<std::size_t>(r)).name;
    const std::string file = d.stem + "_" + std::to_string(k) + ".vtp";
    fs::rename(pieces / (d.stem + "_r" + std::to_string(r) + ".vtp"), pieces / file);
    index += "    <DataSet index=\"" + std::to_string(k) + "\" name=\"" + escaped(name) + "\" file=\"" + escaped(d.stem + "/" + file) + "\"/>\n";
    ++k;
  }
  if (d.volumes)
    for (const auto& [r, hasVolume] : d.written)
    {
      if (!hasVolume)
        continue;
      const std::string name = d.legend->at(static_cast<std::size_t>(r)).name + " (volume)";
      const std::string file = d.stem + "_" + std::to_string(k) + ".vtu";
      fs::rename(pieces / (d.stem + "_v" + std::to_string(r) + ".vtu"), pieces / file);
      index += "    <DataSet index=\"" + std::to_string(k) + "\" name=\"" + escaped(name) + "\" file=\"" + escaped(d.stem + "/" + file) + "\"/>\n";
      ++k;
    }
  (void)n;
  index += "  </vtkMultiBlockDataSet>\n</VTKFile>\n";
  {
    std::ofstream out(d.temporary / d.target.filename(), std::ios::binary);
    out << index;
    if (!out)
      throw std::runtime_error(d.target.string() + ": cannot be written");
  }
  // The pieces' folder first, then the file that refers to it.
  std::error_code ec;
  const fs::path destination = d.folder / d.stem;
  fs::remove_all(destination, ec);
  fs::rename(pieces, destination);
  fs::rename(d.temporary / d.target.filename(), d.target);
  d.finished = true;
}
}
