// The layer-cake workflow on Data/sections/fig14-illustrative.json: six
// layers, a fold and two faults (a normal and a reverse one). The whole job
// (operations, CGAL triangulation and refinement, 1-to-4 refinement, the
// conformal map of every piece, extrusion) and its stages, at the default
// edge length (about 20 000 section triangles after the refinement) and at
// half of it (four times as many).
#include "LayerCakeModel.h"
#include "LayerSolids.h"
#include "LayerTexturing.h"
#include "SMPParallelFor.h"
#include "SectionDocument.h"
#include "SectionMesh.h"


#include <benchmark/benchmark.h>

#include <cmath>

namespace
{
using namespace geosketch;

const SectionDocument& document()
{
  static const SectionDocument d = readSectionDocument(GEOSKETCH_DATA_DIR "/sections/fig14-illustrative.json");
  return d;
}

SectionMeshOptions meshing(int divisor)
{
  SectionMeshOptions o;
  const SectionFrame& f = document().section;
  o.edgeLength = std::hypot(f.width, f.height) / (40.0 * divisor);
  return o;
}

void BM_SectionModel(benchmark::State& state)
{
  const SectionMeshOptions options = meshing(static_cast<int>(state.range(0)));
  std::size_t triangles = 0, solidTriangles = 0;
  for (auto _ : state)
  {
    const LayerCakeModel model = buildLayerCake(document());
    const SectionMesh mesh = refineOneToFour(meshSection(model, options));
    const SectionTexture texture = textureSection(model, mesh, {}, smpFor);
    const std::vector<LayerBlockSolid> solids =
      extrudeBlocks(mesh, texture, document().section.depth, document().section.height);
    triangles = mesh.triangles.size();
    solidTriangles = 0;
    for (const LayerBlockSolid& s : solids)
      solidTriangles += s.triangles.size();
    benchmark::DoNotOptimize(solids.data());
  }
  state.counters["section_triangles"] = static_cast<double>(triangles);
  state.counters["solid_triangles"] = static_cast<double>(solidTriangles);
}
BENCHMARK(BM_SectionModel)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_Operations(benchmark::State& state)
{
  for (auto _ : state)
    benchmark::DoNotOptimize(buildLayerCake(document()).boundaries.size());
}
BENCHMARK(BM_Operations)->Unit(benchmark::kMillisecond);

void BM_Triangulation(benchmark::State& state)
{
  const LayerCakeModel model = buildLayerCake(document());
  const SectionMeshOptions options = meshing(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(meshSection(model, options).triangles.size());
}
BENCHMARK(BM_Triangulation)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_Refinement(benchmark::State& state)
{
  const LayerCakeModel model = buildLayerCake(document());
  const SectionMesh coarse = meshSection(model, meshing(static_cast<int>(state.range(0))));
  for (auto _ : state)
    benchmark::DoNotOptimize(refineOneToFour(coarse).triangles.size());
}
BENCHMARK(BM_Refinement)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_ConformalMap(benchmark::State& state)
{
  const LayerCakeModel model = buildLayerCake(document());
  const SectionMesh mesh = refineOneToFour(meshSection(model, meshing(static_cast<int>(state.range(0)))));
  for (auto _ : state)
    benchmark::DoNotOptimize(textureSection(model, mesh, {}, smpFor).uv.size());
  state.counters["section_triangles"] = static_cast<double>(mesh.triangles.size());
}
BENCHMARK(BM_ConformalMap)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_Extrusion(benchmark::State& state)
{
  const LayerCakeModel model = buildLayerCake(document());
  const SectionMesh mesh = refineOneToFour(meshSection(model, meshing(1)));
  const SectionTexture texture = textureSection(model, mesh, {}, smpFor);
  for (auto _ : state)
    benchmark::DoNotOptimize(extrudeBlocks(mesh, texture, 700, 500).size());
}
BENCHMARK(BM_Extrusion)->Unit(benchmark::kMillisecond);
}

BENCHMARK_MAIN();
