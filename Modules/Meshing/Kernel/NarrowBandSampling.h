// A function sampled on a grid exactly only where it may cross one of its
// iso-values, and interpolated elsewhere (the grid of a geologic model is
// mostly far from any surface).
//
// The function is first evaluated (value and gradient) on a coarse grid,
// every `step` nodes of the fine one. In a cell the value can differ from
// the range [min, max] of its corner values by at most L * d, where d is
// half the cell's diagonal and L bounds the gradient's length, taken as
// `safety` times the largest gradient length at the corners of its coarse
// cell. Where no iso-value lies in [min - L d, max + L d], the nodes of the
// cell take the trilinear interpolation of its corners: they lie on the same
// side of every iso-value as the exact values (under that bound on the
// gradient), which is all that contouring and classification use. Other
// cells are halved (their new corners evaluated exactly) and tested again,
// down to single voxels, whose corners are exact: the exact evaluations
// follow the surfaces in a band a few voxels wide. Tests check the sides
// against exact sampling.
//
// For a function with continuous second derivatives (`curvature`), the
// interpolation error is also bounded by H |d|^2 / 8, with d the cell's
// diagonal and H the Hessian's norm, taken as `safety` times the largest
// change of the gradient along the coarse cell's edges per length; the
// smaller bound decides. Near the surfaces it is the tighter one by far:
// the band is about half as thick (at 200 x 200 x 72, Fig. 14 takes 1.1 M
// exact evaluations instead of 2.6 M).
//
// A node on a face shared by two cells belongs to one of them; when the
// other evaluated it exactly (a surface crossing the edge from that cell),
// the exact value is handed over after all cells, so every end of an edge
// that a surface crosses is exact. The exact values found on the faces are
// kept for the cells on the other side, which refine the face alike: each
// such node is evaluated once, not once per cell (a quarter of the
// evaluations of a faulted model's series at 200 x 200 x 72).
//
// A caller that needs only some nodes (one fault block of a model and the
// nodes next to it) passes them as `needed`: coarse cells without a needed
// node are skipped, and so are the pieces of a cell being refined that hold
// none (a fault block's boundary crossing the cell), and only the needed
// nodes are handed to the sink. Their values are those the whole grid's
// sampling gives them: a piece holding a needed node, on a face or a
// corner, is refined as it would be without `needed`.
#pragma once

#include "MarchingTetrahedra.h"
#include "ParallelFor.h"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <vector>

namespace geosketch
{
struct NarrowBandOptions
{
  int step = 8;        // coarse spacing in fine nodes (refined by halves)
  double safety = 2.0; // gradient bound: safety * the largest at the corners
  // Also bound the interpolation error by the curvature (the Hessian's
  // norm, taken as safety times the largest change of the gradient along
  // the coarse cell's edges per length), and use the smaller bound. Only
  // for functions with continuous second derivatives (a series across its
  // faults is not; one fault block of it is).
  bool curvature = false;
  // The function has a kink at the grid's first and last layers of nodes
  // (rock solids take the functions beyond the model box at the nearest
  // point of the box): no curvature bound in cells that reach them.
  bool kinkAtOuterLayer = false;
  // How `needed` and the sink number node (i, j, k) of the grid:
  // numbering[0] + i numbering[1] + j numbering[2] + k numbering[3]. All
  // zero (the default): the grid's own numbering, x fastest. (A grid that is
  // part of a larger one passes the larger one's.)
  std::array<std::size_t, 4> numbering{ { 0, 0, 0, 0 } };
};

struct NarrowBandStatistics
{
  std::size_t evaluations = 0;  // calls of the function (a node on a face refined from both sides at once may count twice)
  std::size_t exact = 0;        // nodes with an exact value
  std::size_t interpolated = 0; // nodes interpolated (exact + interpolated = all nodes)
};

/// `f(x, g)` returns f(x) and, when g is not null, sets *g = grad f(x)
/// (asked for on the coarse grid only).
using ScalarFunction = std::function<double(const Point3&, Eigen::Vector3d*)>;

/// Receives the value of a node: its index (x fastest, or as
/// NarrowBandOptions::numbering says), the value and
/// whether it is exact. Called once per node, from several threads at once
/// for different nodes.
using SampleSink = std::function<void(std::size_t node, double value, bool exact)>;

/// f on the nodes of `grid`, handed to `sink`: every node when `needed` is
/// null, else exactly the nodes flagged non-zero in `needed` (grid.size()
/// flags, x fastest, or as NarrowBandOptions::numbering says).
void sampleNarrowBand(const ScalarFunction& f, const GridGeometry& grid, const std::vector<double>& isoValues,
  const NarrowBandOptions& options, const ParallelFor& parallel, NarrowBandStatistics* statistics,
  const char* needed, const SampleSink& sink);

/// f on every node of `grid` (x fastest). `isoValues` are the values whose
/// sides matter.
std::vector<double> sampleNarrowBand(const ScalarFunction& f, const GridGeometry& grid,
  const std::vector<double>& isoValues, const NarrowBandOptions& options, const ParallelFor& parallel,
  NarrowBandStatistics* statistics = nullptr);
}
