// Closed solids of the rocks of a geologic model (the map-sketch paper,
// section 7: rock i lies above the surface of its base and below that of the
// next rock, inside its series' region of the series tree, after the faults'
// displacement), capped at the model box.
//
// For every rock a CSG field is sampled on a grid one node larger than the
// box on each side. At a node it is the rock's field in the node's own fault
// block (faults' sides, see GeologicModel::blockOf): the minimum of
//   f_s - v_a            (above the rock's base; not for the oldest rock),
//   v_{a+1} - f_s        (below the next rock's base; not for the youngest),
//   v_0(t) - f_t         (outside every younger series t),
//   +-g_f                (on the block's side of every fault),
//   the six box planes   (left out on the nodes of their own face),
//   -c                   (the kept side of a cut c, when one is given),
// with every function evaluated as in that block; a block's functions are
// also known at the nodes next to it (continued across its faults).
// Marching tetrahedra extract its zero set: one closed, 2-manifold surface
// per rock across its blocks. Each crossing is then placed where the first
// term that is negative at the edge's outside end reaches 0 (each term
// interpolated on its own, with the inside end's block), so rocks meeting at
// a contact share its points; the folds that makes are mended
// (FoldMending.h). Sharp CSG edges: edges between vertices on different
// terms are split at their crease (CreaseSplitting.h). Triangles face
// outward.
//
// Each function is sampled exactly only near its iso-values (the bases of
// its rocks, the fault's zero) and interpolated elsewhere: the grid of a
// geologic model is mostly far from any surface (NarrowBandSampling.h).
// It is sampled on the box's nodes only: beyond the box the functions are
// taken at the nearest point of the box, so the layer of nodes outside it
// copies the nearest node of the box.
#pragma once

#include "GeologicModel.h"
#include "MarchingTetrahedra.h"
#include "ParallelFor.h"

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
  bool snap = true;                // split triangles at CSG edges (sharp creases)
  /// Find each rock's set exactly for the functions' interpolants
  /// (CsgTetrahedra.h) instead of marching tetrahedra on the minimum of its
  /// terms: creases as sharp as the interpolants cross, a wedge thinner than
  /// the grid kept to its edge, the rocks tiling the box to rounding. `snap`
  /// and the crease statistics do not apply.
  bool exactCsg = false;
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
  /// Measure the creases for the report (how many split points reached
  /// both surfaces, and how near): two more exact evaluations per split
  /// point, so off unless asked for.
  bool measureCreases = false;
};

struct RockSolidsReport
{
  std::size_t exact = 0;        // function evaluations
  std::size_t interpolated = 0; // function values interpolated far from their surfaces
  // Wall-clock seconds of the phases.
  double sampling = 0.0;   // the functions on the grid (blocks, series, faults)
  double extraction = 0.0; // labels, CSG fields and marching tetrahedra
  double creases = 0.0;    // splitting at CSG edges
  // Crease splitting (CreaseSplitting.h), over all rocks; the residual in
  // units of the smallest grid spacing. Only with
  // RockSolidsOptions::measureCreases (zero otherwise).
  std::size_t creaseSplits = 0, creaseProjected = 0, creasePartly = 0, steepCreaseSplits = 0, steepCreaseSharp = 0;
  double creaseResidual = 0.0;
  std::size_t verticesOffTheirTerm = 0; // CreaseStatistics::offTheirTerm
  // Folds that moving the crossings along their edges made (FoldMending.h):
  // mended by flipping an edge, or by points taken back.
  std::size_t foldFlips = 0, foldsRestored = 0;
};

/// One solid per rock that the grid finds (a rock thinner than the sampling
/// everywhere may have none). Throws std::invalid_argument for a resolution
/// below 2 along an axis, a model of more than 64 faults, or (exactCsg) a
/// rock with more than 64 terms in a fault block.
std::vector<RockSolid> rockSolids(const GeologicModel& model, const RockSolidsOptions& options,
  const ParallelFor& parallel = sequentialFor, RockSolidsReport* report = nullptr);

/// The volume enclosed by a closed, outward-oriented triangle mesh.
double enclosedVolume(const TriangleMesh& mesh);
}
