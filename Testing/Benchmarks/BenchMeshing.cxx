// vtkMarchingTetrahedra against vtkFlyingEdges3D on the same field: a wavy
// layered field (a folded bed surface crossing the grid) sampled on
// 200 x 200 x 72 and 50 x 50 x 18 grids, the resolutions of `build`.
#include "vtkMarchingTetrahedra.h"

#include "vtkDoubleArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace
{
vtkSmartPointer<vtkImageData> wavyField(int nx, int ny, int nz)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->SetSpacing(1000.0 / (nx - 1), 1000.0 / (ny - 1), 400.0 / (nz - 1));
  image->SetOrigin(0, 0, -400);
  vtkNew<vtkDoubleArray> f;
  f->SetName("f");
  f->SetNumberOfTuples(static_cast<vtkIdType>(nx) * ny * nz);
  vtkIdType n = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
      {
        const double x = i * 1000.0 / (nx - 1), y = j * 1000.0 / (ny - 1), z = -400 + k * 400.0 / (nz - 1);
        // Four folded beds: the field's fractional part crosses 0.5 on each.
        f->SetValue(n++, std::sin((z + 40 * std::sin(x / 150) * std::cos(y / 210)) / 45.0));
      }
  image->GetPointData()->SetScalars(f);
  return image;
}

void BM_MarchingTetrahedra(benchmark::State& state)
{
  vtkSMPTools::Initialize(static_cast<int>(state.range(3)));
  auto image = wavyField(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), static_cast<int>(state.range(2)));
  vtkNew<vtkMarchingTetrahedra> filter;
  filter->SetInputData(image);
  filter->SetValue(0.0);
  for (auto _ : state)
  {
    filter->Modified();
    filter->Update();
  }
  state.counters["triangles"] = double(filter->GetOutput()->GetNumberOfCells());
}

void BM_FlyingEdges3D(benchmark::State& state)
{
  vtkSMPTools::Initialize(static_cast<int>(state.range(3)));
  auto image = wavyField(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), static_cast<int>(state.range(2)));
  vtkNew<vtkFlyingEdges3D> filter;
  filter->SetInputData(image);
  filter->SetValue(0, 0.0);
  filter->ComputeNormalsOff();
  filter->ComputeGradientsOff();
  filter->ComputeScalarsOff();
  for (auto _ : state)
  {
    filter->Modified();
    filter->Update();
  }
  state.counters["triangles"] = double(filter->GetOutput()->GetNumberOfCells());
}
}

// Arguments: nx, ny, nz, threads. Each configuration runs marching
// tetrahedra, then flying edges, so that the two compared run close in time
// on a shared machine.
int main(int argc, char** argv)
{
  for (const std::vector<std::int64_t>& args : std::vector<std::vector<std::int64_t>>{
         { 200, 200, 72, 2 }, { 200, 200, 72, 1 }, { 50, 50, 18, 2 }, { 50, 50, 18, 1 } })
  {
    benchmark::RegisterBenchmark("BM_MarchingTetrahedra", BM_MarchingTetrahedra)
      ->Args(args)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
    benchmark::RegisterBenchmark("BM_FlyingEdges3D", BM_FlyingEdges3D)
      ->Args(args)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
    return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
