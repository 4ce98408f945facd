#include "RockSolids.h"

#include "ModelSampler.h"
#include "RockMesher.h"

#include <Eigen/Geometry>

#include <chrono>

namespace geosketch
{
double enclosedVolume(const TriangleMesh& m)
{
  double v = 0;
  for (const auto& t : m.triangles)
    v += m.points[static_cast<std::size_t>(t[0])].dot(
           m.points[static_cast<std::size_t>(t[1])].cross(m.points[static_cast<std::size_t>(t[2])])) /
      6.0;
  return v;
}

std::vector<RockSolid> rockSolids(const GeologicModel& model, const RockSolidsOptions& options, const ParallelFor& parallel,
  RockSolidsReport* report)
{
  const auto start = std::chrono::steady_clock::now();
  ModelSampler sampler;
  const std::shared_ptr<const ModelSamples> samples = sampler.sample(model, options.nx, options.ny, options.nz, options.coarseStep, parallel);
  RockSolidsReport made;
  made.exact = sampler.lastSampling().evaluations;
  made.sampling = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RockMesher mesher(false);
  SharedRockSolids shared = mesher.mesh(model, *samples, options, parallel, &made);
  if (report)
    *report = std::move(made);
  // (A mesher that keeps nothing hands out its own solids only: moved out.)
  std::vector<RockSolid> solids;
  solids.reserve(shared.size());
  for (auto& s : shared)
    solids.push_back(shared.size() && s.use_count() == 1 ? std::move(const_cast<RockSolid&>(*s)) : *s);
  return solids;
}

void rockSolids(const GeologicModel& model, const RockSolidsOptions& options, const ParallelFor& parallel,
  const std::function<void(RockSolid&&)>& sink, RockSolidsReport* report)
{
  const auto start = std::chrono::steady_clock::now();
  ModelSampler sampler;
  std::shared_ptr<const ModelSamples> samples =
    sampler.sample(model, options.nx, options.ny, options.nz, options.coarseStep, parallel);
  sampler.clear(); // (the samples are then held here only, and let go by the mesher)
  RockSolidsReport made;
  made.exact = sampler.lastSampling().evaluations;
  made.sampling = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RockMesher mesher(false);
  mesher.meshEach(model, std::move(samples), options, parallel, sink, &made);
  if (report)
    *report = std::move(made);
}
}
