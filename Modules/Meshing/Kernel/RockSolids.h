// Closed solids of the rocks of a geologic model (the map-sketch paper,
// section 7: rock i lies above the surface of its base and below that of the
// next rock, inside its series' region of the series tree, after the faults'
// displacement), capped at the model box.
//
// In each fault block (faults' sides, see GeologicModel::blockOf) a rock is
// the intersection of half-spaces of its terms:
//   f_s - v_a >= 0       (above the rock's base; not for the oldest rock),
//   v_{a+1} - f_s >= 0   (below the next rock's base; not for the youngest),
//   v_0(t) - f_t >= 0    (outside every younger series t),
//   +-g_f >= 0           (on the block's side of every fault),
//   -c >= 0              (the kept side of a cut c, when one is given),
// every function evaluated as in that block, and inside the box. The rock is
// the union of these sets over the blocks, and its surface is found exactly
// for the functions' interpolants on a grid (CsgTetrahedra.h): sharp creases
// where two of them cross (a layer against an unconformity or a fault), a
// wedge thinner than the grid kept to its edge, the caps on the box's faces,
// and the rocks tiling the box to rounding. A term that is the same function
// in several blocks (a fault's, as far as the younger faults' sides agree; a
// series', as far as the sides of the faults that displace it agree) is one
// function there: the blocks meet exactly, and where a rock lies on both
// sides of a fault it has no face on it. Triangles face outward.
//
// Each function is sampled exactly only near its iso-values (the bases of
// its rocks, the fault's zero) and interpolated elsewhere: the grid of a
// geologic model is mostly far from any surface (NarrowBandSampling.h).
// A block's functions are also sampled at the nodes next to it (continued
// across its faults), and beyond the nodes of its blocks a function takes
// the last known value along x, then y, then z.
#pragma once

#include "GeologicModel.h"
#include "MarchingTetrahedra.h"
#include "ParallelFor.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace geosketch
{
struct RockSolid
{
  int rock = -1;   // index into GeologicModel::rockNames()
  int series = -1; // index into the interpretation's series
  TriangleMesh mesh;
  double volume = 0.0; // enclosed by the surface (divergence theorem)
};

/// Solids shared read-only: what a RockMesher keeps and hands out (a rock
/// kept from the last meshing is the same object).
using SharedRockSolids = std::vector<std::shared_ptr<const RockSolid>>;

struct RockSolidsOptions
{
  int nx = 100, ny = 100, nz = 36; // grid points across the model box
  /// Functions are evaluated exactly every coarseStep nodes and near their
  /// iso-values, interpolated elsewhere (NarrowBandSampling.h); 1: exactly
  /// everywhere.
  int coarseStep = 8;
  /// A cut (none when empty): the solids keep only where cut(x) <= 0, the
  /// part where it is positive removed, with a sharp face on cut(x) = 0 in
  /// each rock (a capped section). `cut(x, g)` returns the value and, when g
  /// is not null, sets *g to the gradient. It must be continuous with a
  /// bounded gradient (a signed distance, a plane).
  std::function<double(const Point3&, Eigen::Vector3d*)> cut;
  /// The cut's identity for a RockMesher that meshes again: the same
  /// non-zero id as last time says the cut is the same (its samples are
  /// kept); 0 says nothing.
  std::uint64_t cutId = 0;
};

struct RockSolidsReport
{
  std::size_t exact = 0;        // function evaluations
  std::size_t interpolated = 0; // function values interpolated far from their surfaces
  // Wall-clock seconds of the phases.
  double sampling = 0.0;   // the functions on the grid (blocks, series, faults)
  double extraction = 0.0; // the rocks' sets and their surfaces
  // What was made and what was kept (RockMesher).
  std::size_t classesMade = 0, classesKept = 0;
  std::size_t rocksKept = 0;
  std::vector<int> meshedRocks; // the rocks meshed (indices into GeologicModel::rockNames())
};

/// One solid per rock that the grid finds (a rock thinner than the sampling
/// everywhere may have none): the model sampled (ModelSampler.h) and meshed
/// (RockMesher.h), nothing kept. Throws std::invalid_argument for a
/// resolution below 2 along an axis, a model of more than 64 faults, or a
/// rock with more than 64 terms in a fault block.
std::vector<RockSolid> rockSolids(const GeologicModel& model, const RockSolidsOptions& options,
  const ParallelFor& parallel = sequentialFor, RockSolidsReport* report = nullptr);

/// The same, each solid handed to `sink` as soon as it is made (from the
/// thread that made it, in no set order), nothing kept: the samples are let
/// go once the rocks' sets are made, and each solid once the sink has it,
/// so that a large model's solids need not be in memory all at once (what
/// `geosketch build` writes rock by rock).
void rockSolids(const GeologicModel& model, const RockSolidsOptions& options, const ParallelFor& parallel,
  const std::function<void(RockSolid&&)>& sink, RockSolidsReport* report = nullptr);

/// About the memory the rock solids of `model` take on a grid of nx x ny x
/// nz nodes across its box, at the most (bytes): per node, the blocks, each
/// fault's and series' samples, their classes (more of them with more
/// faults) and the extraction's signs; the solids themselves come on top
/// (they grow with the surfaces, not with the grid).
std::size_t rockSolidsMemory(const GeologicModel& model, int nx, int ny, int nz);

/// The memory this machine has available (bytes; Linux's MemAvailable, 0
/// when it cannot tell).
std::size_t availableMemory();

/// Throws std::length_error, saying how much memory the grid would need and
/// how much there is, when rockSolidsMemory exceeds availableMemory: a grid
/// too large is refused before any work.
void checkRockSolidsMemory(const GeologicModel& model, int nx, int ny, int nz);

/// The volume enclosed by a closed, outward-oriented triangle mesh.
double enclosedVolume(const TriangleMesh& mesh);
}
