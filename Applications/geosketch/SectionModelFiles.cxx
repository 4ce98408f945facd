#include "SectionModelFiles.h"

#include "OutputFiles.h"

#include "DocumentError.h"
#include "TexturedMeshFiles.h"

#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkLithologyPatternSource.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <filesystem>
#include <map>
#include <stdexcept>

namespace geosketch::cli
{
namespace
{
std::string patternOf(vtkPolyData* poly)
{
  auto* a = vtkStringArray::SafeDownCast(poly->GetFieldData()->GetAbstractArray("Pattern"));
  return a && a->GetNumberOfValues() ? a->GetValue(0) : "";
}

double fieldValue(vtkPolyData* poly, const char* name, int component, double fallback)
{
  vtkDataArray* a = poly->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() && a->GetNumberOfComponents() > component ? a->GetComponent(0, component)
                                                                                : fallback;
}

/// The PNG file of a layer's pattern tile.
std::string patternPng(const std::string& pattern, const std::array<double, 3>& color)
{
  vtkNew<vtkLithologyPatternSource> tile;
  tile->SetPattern(pattern.c_str());
  tile->SetColor(color[0], color[1], color[2]);
  vtkNew<vtkPNGWriter> writer;
  writer->WriteToMemoryOn();
  writer->SetInputConnection(tile->GetOutputPort());
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (!bytes)
    throw std::runtime_error("the " + pattern + " pattern could not be encoded");
  return std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)), static_cast<std::size_t>(bytes->GetNumberOfTuples()));
}

/// The layer blocks as textured meshes, one material per layer.
void texturedMeshes(vtkMultiBlockDataSet* layers, const std::string& imageStem, std::vector<TexturedMesh>& meshes,
  std::vector<TexturedMaterial>& materials)
{
  std::map<int, int> materialOfLayer;
  for (unsigned int b = 0; b < layers->GetNumberOfBlocks(); ++b)
  {
    vtkPolyData* poly = vtkPolyData::SafeDownCast(layers->GetBlock(b));
    if (!poly)
      continue;
    const int layer = static_cast<int>(fieldValue(poly, "Layer", 0, 0));
    if (!materialOfLayer.count(layer))
    {
      TexturedMaterial m;
      m.name = "layer" + std::to_string(layer);
      m.color = { fieldValue(poly, "Color", 0, 0.7), fieldValue(poly, "Color", 1, 0.7),
        fieldValue(poly, "Color", 2, 0.7) };
      m.opacity = fieldValue(poly, "Opacity", 0, 1.0);
      const std::string pattern = patternOf(poly);
      if (!pattern.empty())
      {
        m.png = patternPng(pattern, m.color);
        m.imageFile = imageStem + "-" + m.name + ".png";
      }
      materialOfLayer[layer] = static_cast<int>(materials.size());
      materials.push_back(std::move(m));
    }
    TexturedMesh mesh;
    mesh.name = layers->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
    mesh.material = materialOfLayer[layer];
    vtkDataArray* normals = poly->GetPointData()->GetNormals();
    vtkDataArray* tcoords = poly->GetPointData()->GetTCoords();
    for (vtkIdType p = 0; p < poly->GetNumberOfPoints(); ++p)
    {
      double x[3];
      poly->GetPoint(p, x);
      mesh.points.emplace_back(x[0], x[1], x[2]);
      double* n = normals->GetTuple3(p);
      mesh.normals.emplace_back(n[0], n[1], n[2]);
      double* t = tcoords->GetTuple2(p);
      mesh.uv.emplace_back(t[0], t[1]);
    }
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < poly->GetNumberOfCells(); ++c)
    {
      poly->GetCellPoints(c, ids);
      mesh.triangles.push_back({ static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)),
        static_cast<int>(ids->GetId(2)) });
    }
    meshes.push_back(std::move(mesh));
  }
}
}

void writeSectionModel(vtkMultiBlockDataSet* model, const std::string& path)
{
  const std::string ext = extensionOf(path);
  if (ext != ".vtm" && ext != ".gltf" && ext != ".obj")
    throw DocumentError(path, "", "the output must end in .vtm, .gltf or .obj");
  if (ext == ".vtm")
    return writeMultiBlock(model, path);
  namespace fs = std::filesystem;
  const fs::path target(path);
  const std::string stem = target.stem().string();
  std::vector<TexturedMesh> meshes;
  std::vector<TexturedMaterial> materials;
  texturedMeshes(vtkMultiBlockDataSet::SafeDownCast(model->GetBlock(0)), stem, meshes, materials);
  if (ext == ".gltf")
    return writeFilesAtomically({ { path, formatGltf(meshes, materials) } });
  // OBJ: the pattern images and the MTL beside it, the OBJ last.
  const fs::path folder = target.parent_path();
  std::vector<std::pair<std::string, std::string>> files;
  for (const TexturedMaterial& m : materials)
    if (!m.imageFile.empty())
      files.emplace_back((folder / m.imageFile).string(), m.png);
  const std::string mtl = stem + ".mtl";
  files.emplace_back((folder / mtl).string(), formatMtl(materials));
  files.emplace_back(path, formatTexturedObj(meshes, materials, mtl));
  writeFilesAtomically(files);
}
}
