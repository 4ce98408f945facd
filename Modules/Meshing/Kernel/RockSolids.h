// Closed solids of the rocks of a geologic model (the map-sketch paper,
// section 7: rock i lies above the surface of its base and below that of the
// next rock, inside its series' region of the series tree, after the faults'
// displacement), capped at the model box.
//
// For every fault block (faults' sides, see GeologicModel::blockOf) and every
// rock, a CSG field is sampled on a grid one node larger than the box on each
// side: the minimum of
//   f_s - v_a            (above the rock's base; not for the oldest rock),
//   v_{a+1} - f_s        (below the next rock's base; not for the youngest),
//   v_0(t) - f_t         (outside every younger series t),
//   +-g_f                (on the block's side of every fault),
//   the six box planes,
// with every function evaluated as in that block, so each is smooth across
// the faults. Marching tetrahedra extract its zero set: a closed, 2-manifold
// surface (one per block and rock, all of a rock's pieces together). Where
// two or more of the terms are near zero at a vertex (a layer meeting an
// unconformity, a fault or the box), the vertex is projected onto their
// intersection with the exact functions (Gauss-Newton, minimum-norm steps),
// so CSG edges are sharp rather than rounded off by the sampling. Triangles
// face outward.
#pragma once

#include "GeologicModel.h"
#include "MarchingTetrahedra.h"

#include <functional>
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

struct RockSolidsOptions
{
  int nx = 100, ny = 100, nz = 36; // grid points across the model box
  bool snap = true;                // project vertices onto CSG edges
};

/// Runs body(begin, end) over [0, count), possibly in parallel.
using ParallelFor = std::function<void(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body)>;
void sequentialFor(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body);

/// One solid per rock that the grid finds (a rock thinner than the sampling
/// everywhere may have none). Throws std::invalid_argument for a resolution
/// below 2 along an axis, or a model of more than 64 faults.
std::vector<RockSolid> rockSolids(const GeologicModel& model, const RockSolidsOptions& options,
  const ParallelFor& parallel = sequentialFor);

/// The volume enclosed by a closed, outward-oriented triangle mesh.
double enclosedVolume(const TriangleMesh& mesh);
}
