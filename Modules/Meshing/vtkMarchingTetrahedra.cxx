#include "vtkMarchingTetrahedra.h"

#include "MarchingTetrahedra.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkMarchingTetrahedra);

vtkMarchingTetrahedra::vtkMarchingTetrahedra()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkMarchingTetrahedra::~vtkMarchingTetrahedra() = default;

int vtkMarchingTetrahedra::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

namespace
{
/// The field's gradient at a grid point by central differences (one-sided
/// on the grid's sides).
Eigen::Vector3d gridGradient(const geosketch::GridGeometry& g, const std::vector<double>& f, int i, int j, int k)
{
  auto at = [&](int a, int b, int c)
  { return f[static_cast<std::size_t>(a + g.nx * (b + static_cast<std::int64_t>(g.ny) * c))]; };
  const int n[3] = { g.nx, g.ny, g.nz };
  int c[3] = { i, j, k };
  Eigen::Vector3d out;
  for (int a = 0; a < 3; ++a)
  {
    int lo[3] = { c[0], c[1], c[2] }, hi[3] = { c[0], c[1], c[2] };
    lo[a] = std::max(0, c[a] - 1);
    hi[a] = std::min(n[a] - 1, c[a] + 1);
    const double h = (hi[a] - lo[a]) * g.spacing(a);
    out(a) = h > 0 ? (at(hi[0], hi[1], hi[2]) - at(lo[0], lo[1], lo[2])) / h : 0.0;
  }
  return out;
}
}

int vtkMarchingTetrahedra::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector);
  if (!input || !output)
    return 0;
  if (!scalars)
  {
    vtkErrorMacro(<< "no point scalars to contour");
    return 0;
  }
  int dims[3];
  input->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    vtkWarningMacro(<< "the image has fewer than 2 points along an axis: no surface");
    return 1;
  }
  geosketch::GridGeometry grid;
  double origin[3], spacing[3];
  input->GetOrigin(origin);
  input->GetSpacing(spacing);
  grid.origin = geosketch::Point3(origin[0], origin[1], origin[2]);
  grid.spacing = geosketch::Point3(spacing[0], spacing[1], spacing[2]);
  grid.nx = dims[0], grid.ny = dims[1], grid.nz = dims[2];
  const vtkIdType n = static_cast<vtkIdType>(grid.size());
  std::vector<double> values(static_cast<std::size_t>(n));
  const int component = 0;
  vtkSMPTools::For(0, n,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType p = b; p < e; ++p)
        values[static_cast<std::size_t>(p)] = scalars->GetComponent(p, component);
    });

  // Slabs of about 4 voxel layers, at least one per thread's worth of work.
  const int layers = grid.nz - 1;
  const int perSlab = std::max(1, std::min(4, layers / 8));
  const int slabCount = (layers + perSlab - 1) / perSlab;
  std::vector<geosketch::SlabSurface> slabs(static_cast<std::size_t>(slabCount));
  vtkSMPTools::For(0, slabCount, 1,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType s = b; s < e; ++s)
      {
        const int k0 = static_cast<int>(s) * perSlab;
        slabs[static_cast<std::size_t>(s)] =
          geosketch::extractSlab(grid, values.data(), this->Value, k0, std::min(k0 + perSlab, layers));
      }
    });
  this->UpdateProgress(0.7);
  const geosketch::TriangleMesh mesh = geosketch::mergeSlabs(slabs);

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.points.size()));
  for (std::size_t p = 0; p < mesh.points.size(); ++p)
    points->SetPoint(static_cast<vtkIdType>(p), mesh.points[p].data());
  vtkNew<vtkCellArray> triangles;
  triangles->AllocateExact(static_cast<vtkIdType>(mesh.triangles.size()), 3 * static_cast<vtkIdType>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    triangles->InsertNextCell(3, ids);
  }
  output->SetPoints(points);
  output->SetPolys(triangles);

  if (this->ComputeNormals)
  {
    vtkNew<vtkFloatArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(static_cast<vtkIdType>(mesh.points.size()));
    // The gradient at a surface point: interpolated between the grid points
    // of its edge (the nearest grid point's cell is found from the position).
    vtkSMPTools::For(0, static_cast<vtkIdType>(mesh.points.size()),
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType p = b; p < e; ++p)
        {
          const geosketch::Point3& x = mesh.points[static_cast<std::size_t>(p)];
          Eigen::Vector3d g = Eigen::Vector3d::Zero();
          // Trilinear interpolation of the grid gradients of the voxel holding x.
          int c[3];
          double w[3];
          const int nd[3] = { grid.nx, grid.ny, grid.nz };
          for (int a = 0; a < 3; ++a)
          {
            const double u = (x(a) - grid.origin(a)) / grid.spacing(a);
            c[a] = std::clamp(static_cast<int>(std::floor(u)), 0, nd[a] - 2);
            w[a] = std::clamp(u - c[a], 0.0, 1.0);
          }
          for (int corner = 0; corner < 8; ++corner)
          {
            const int d[3] = { corner & 1, (corner >> 1) & 1, (corner >> 2) & 1 };
            const double weight = (d[0] ? w[0] : 1 - w[0]) * (d[1] ? w[1] : 1 - w[1]) * (d[2] ? w[2] : 1 - w[2]);
            if (weight > 0)
              g += weight * gridGradient(grid, values, c[0] + d[0], c[1] + d[1], c[2] + d[2]);
          }
          const double len = g.norm();
          if (len > 0)
            g /= len;
          normals->SetTuple3(p, g.x(), g.y(), g.z());
        }
      });
    output->GetPointData()->SetNormals(normals);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMarchingTetrahedra::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Value: " << this->Value << "\n";
  os << indent << "ComputeNormals: " << (this->ComputeNormals ? "On" : "Off") << "\n";
}
