#include "RockSolids.h"

#include "ModelSampler.h"
#include "RockMesher.h"

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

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

std::size_t rockSolidsMemory(const GeologicModel& model, int nx, int ny, int nz)
{
  const double nodes = (static_cast<double>(nx) + 2) * (static_cast<double>(ny) + 2) * (static_cast<double>(nz) + 2);
  const double faults = static_cast<double>(model.faults().size()), series = static_cast<double>(model.numberOfSeries());
  // Per node: the block's mask and index (12 bytes); each fault's and each
  // series' samples (8); the classes, as many grids' worth as functions
  // times (1 + faults / 4) (Hamersley's 6 faults and 1 series: 12 measured
  // against 17.5 here); the extraction's signs and the grid's own output (16).
  const double classes = (faults + series) * (1.0 + faults / 4.0);
  return static_cast<std::size_t>(nodes * (12.0 + 8.0 * (faults + series) + 8.0 * classes + 16.0));
}

std::size_t availableMemory()
{
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::size_t value = 0;
  std::string unit;
  while (meminfo >> key >> value)
  {
    std::getline(meminfo, unit);
    if (key == "MemAvailable:")
      return value * 1024;
  }
  return 0;
}

void checkRockSolidsMemory(const GeologicModel& model, int nx, int ny, int nz)
{
  const std::size_t needed = rockSolidsMemory(model, nx, ny, nz), available = availableMemory();
  if (available == 0 || needed <= available)
    return;
  auto gigabytes = [](std::size_t bytes)
  {
    std::ostringstream out;
    out.precision(bytes < (std::size_t(10) << 30) ? 2 : 3);
    out << static_cast<double>(bytes) / double(std::size_t(1) << 30) << " GB";
    return out.str();
  };
  throw std::length_error("a grid of " + std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz) +
    " nodes would need about " + gigabytes(needed) + " of memory for the rock solids, and this machine has " +
    gigabytes(available) + " available: choose a coarser resolution");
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
