#include "vtkMarchingTetrahedra.h"

#include "MarchingTetrahedra.h"
#include "SMPParallelFor.h"

#include "vtkArrayDispatch.h"
#include "vtkCellArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

vtkStandardNewMacro(vtkMarchingTetrahedra);

int vtkMarchingTetrahedra::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

namespace
{
/// The field's gradient at a grid point by central differences (one-sided
/// on the grid's sides).
Eigen::Vector3d gridGradient(const geosketch::GridGeometry& g, const double* f, int i, int j, int k)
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

/// Copies component 0 of any array to double, without a virtual call per value.
struct CopyComponent
{
  template <typename Array>
  void operator()(Array* array, double* out) const
  {
    const auto tuples = vtk::DataArrayTupleRange(array);
    vtkSMPTools::For(0, tuples.size(),
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType t = b; t < e; ++t)
          out[t] = static_cast<double>(tuples[t][0]);
      });
  }
};

/// Normals: the gradient at each surface point, interpolated trilinearly
/// between the grid gradients of the voxel holding it, normalised.
template <typename Real>
void gradientNormals(const geosketch::GridGeometry& grid, const double* values, const Real* points, vtkIdType count, float* normals)
{
  vtkSMPTools::For(0, count,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType p = b; p < e; ++p)
      {
        const Real* x = points + 3 * p;
        Eigen::Vector3d g = Eigen::Vector3d::Zero();
        int c[3];
        double w[3];
        const int nd[3] = { grid.nx, grid.ny, grid.nz };
        for (int a = 0; a < 3; ++a)
        {
          const double u = (static_cast<double>(x[a]) - grid.origin(a)) / grid.spacing(a);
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
        float* n = normals + 3 * p;
        n[0] = static_cast<float>(g.x()), n[1] = static_cast<float>(g.y()), n[2] = static_cast<float>(g.z());
      }
    });
}

/// `cache` if nobody else holds it (the output that had it was released),
/// else a new array put in the cache: steady runs refill the same memory
/// instead of faulting in fresh pages.
template <typename Array>
Array* reusable(vtkSmartPointer<Array>& cache, int components)
{
  if (!cache || cache->GetReferenceCount() > 1)
  {
    cache = vtkSmartPointer<Array>::New();
    cache->SetNumberOfComponents(components);
  }
  return cache;
}

/// Fills the points and the triangles (connectivity and offsets in arrays of
/// type IdArray) of the extraction.
template <typename IdArray>
void fillCells(const geosketch::MarchingTetrahedraExtraction& extraction, void* xyz, bool asDouble,
  vtkSmartPointer<IdArray>& connectivityCache, vtkSmartPointer<IdArray>& offsetsCache, vtkCellArray* cells)
{
  using Id = typename IdArray::ValueType;
  const vtkIdType count = extraction.numberOfTriangles();
  IdArray* connectivity = reusable(connectivityCache, 1);
  connectivity->SetNumberOfValues(3 * count);
  IdArray* offsets = reusable(offsetsCache, 1);
  offsets->SetNumberOfValues(count + 1);
  Id* offset = offsets->GetPointer(0);
  vtkSMPTools::For(0, count + 1,
    [offset](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType t = b; t < e; ++t)
        offset[t] = static_cast<Id>(3 * t);
    });
  if (asDouble)
    extraction.fill(static_cast<double*>(xyz), connectivity->GetPointer(0));
  else
    extraction.fill(static_cast<float*>(xyz), connectivity->GetPointer(0));
  cells->SetData(offsets, connectivity);
}
}

/// What the filter keeps from one run to the next.
struct vtkMarchingTetrahedra::Internals
{
  geosketch::MarchingTetrahedraExtraction Extraction{ geosketch::smpFor };
  std::vector<double> Values; // non-double scalars as double
  vtkSmartPointer<vtkFloatArray> FloatPoints, Normals;
  vtkSmartPointer<vtkDoubleArray> DoublePoints;
  vtkSmartPointer<vtkTypeInt32Array> Connectivity32, Offsets32;
  vtkSmartPointer<vtkTypeInt64Array> Connectivity64, Offsets64;
};

vtkMarchingTetrahedra::vtkMarchingTetrahedra()
  : Internal(new Internals)
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkMarchingTetrahedra::~vtkMarchingTetrahedra()
{
  delete this->Internal;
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
  if (scalars->GetNumberOfTuples() < n)
  {
    vtkErrorMacro(<< "the scalars have fewer values than the image has points");
    return 0;
  }

  // The values as double: in place when they already are, else copied.
  Internals& kept = *this->Internal;
  const double* values = nullptr;
  vtkDoubleArray* doubles = vtkDoubleArray::FastDownCast(scalars);
  if (doubles && doubles->GetNumberOfComponents() == 1)
    values = doubles->GetPointer(0);
  else
  {
    kept.Values.resize(static_cast<std::size_t>(n));
    if (!vtkArrayDispatch::Dispatch::Execute(scalars, CopyComponent{}, kept.Values.data()))
      CopyComponent{}(scalars, kept.Values.data());
    values = kept.Values.data();
  }

  geosketch::MarchingTetrahedraExtraction& extraction = kept.Extraction;
  extraction.extract(grid, values, this->Value);
  this->UpdateProgress(0.5);
  const vtkIdType pointCount = extraction.numberOfPoints();
  const vtkIdType triangleCount = extraction.numberOfTriangles();

  vtkNew<vtkPoints> points;
  const bool asDouble = this->OutputPointsPrecision == vtkAlgorithm::DOUBLE_PRECISION;
  vtkDataArray* coordinates = asDouble ? static_cast<vtkDataArray*>(reusable(kept.DoublePoints, 3))
                                       : static_cast<vtkDataArray*>(reusable(kept.FloatPoints, 3));
  coordinates->SetNumberOfTuples(pointCount);
  points->SetData(coordinates);
  void* xyz = coordinates->GetVoidPointer(0);
  vtkNew<vtkCellArray> triangles;
  // 32-bit cell storage when the ids fit: half the memory to write.
  if (pointCount <= VTK_TYPE_INT32_MAX && 3 * triangleCount <= VTK_TYPE_INT32_MAX)
    fillCells(extraction, xyz, asDouble, kept.Connectivity32, kept.Offsets32, triangles);
  else
    fillCells(extraction, xyz, asDouble, kept.Connectivity64, kept.Offsets64, triangles);
  output->SetPoints(points);
  output->SetPolys(triangles);

  if (this->ComputeNormals)
  {
    vtkFloatArray* normals = reusable(kept.Normals, 3);
    normals->SetName("Normals");
    normals->SetNumberOfTuples(pointCount);
    if (asDouble)
      gradientNormals(grid, values, static_cast<const double*>(xyz), pointCount, normals->GetPointer(0));
    else
      gradientNormals(grid, values, static_cast<const float*>(xyz), pointCount, normals->GetPointer(0));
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
  os << indent << "OutputPointsPrecision: " << this->OutputPointsPrecision << "\n";
}
