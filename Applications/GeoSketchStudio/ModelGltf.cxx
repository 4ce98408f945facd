#include "ModelGltf.h"

#include "TexturedMeshFiles.h"

#include "vtkCellArray.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <Eigen/Geometry>

namespace geosketch::studio
{
std::string modelGltf(vtkMultiBlockDataSet* solids)
{
  std::vector<TexturedMesh> meshes;
  std::vector<TexturedMaterial> materials;
  for (unsigned int b = 0; solids && b < solids->GetNumberOfBlocks(); ++b)
  {
    auto* surface = vtkPolyData::SafeDownCast(solids->GetBlock(b));
    if (!surface || surface->GetNumberOfPolys() == 0)
      continue;
    const char* name = solids->HasMetaData(b) ? solids->GetMetaData(b)->Get(vtkCompositeDataSet::NAME()) : nullptr;
    TexturedMaterial material;
    material.name = name ? name : "rock " + std::to_string(b);
    if (vtkDataArray* color = surface->GetFieldData()->GetArray("Color"); color && color->GetNumberOfComponents() == 3)
      for (int c = 0; c < 3; ++c)
        material.color[static_cast<std::size_t>(c)] = color->GetComponent(0, c);
    TexturedMesh mesh;
    mesh.name = material.name;
    mesh.material = static_cast<int>(materials.size());
    vtkNew<vtkIdList> cell;
    vtkCellArray* polys = surface->GetPolys();
    for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
    {
      polys->GetCellAtId(c, cell);
      if (cell->GetNumberOfIds() != 3)
        continue;
      Point3 p[3];
      for (int k = 0; k < 3; ++k)
        surface->GetPoint(cell->GetId(k), p[k].data());
      Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
      n = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d(0, 0, 1);
      const int first = static_cast<int>(mesh.points.size());
      for (int k = 0; k < 3; ++k)
      {
        mesh.points.push_back(p[k]);
        mesh.normals.push_back(n);
      }
      mesh.triangles.push_back({ first, first + 1, first + 2 });
    }
    meshes.push_back(std::move(mesh));
    materials.push_back(std::move(material));
  }
  return formatGltf(meshes, materials);
}
}
