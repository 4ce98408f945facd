// The samples of one function class on the box's nodes, as every rock's
// CSG set reads them (RockSolids.h, CsgTetrahedra.h). A class is a function
// (a series' or a fault's) with the sides of the faults it depends on
// fixed (RockTerms.h termDependence): within the blocks of one class it is
// one smooth function, so the blocks meet exactly where the rock goes on
// across a fault.
//
// Its value at a node: the function as in the node's own block when that
// block is of the class, else as in a block of the class that the node is a
// ghost of (FaultBlocks.h). Beyond every block of the class and its ghosts
// the last known value along x, else y, else z stands in, so the function
// stays continuous in size there (a constant far outside would push the
// values next to it off 0 by its size, CsgTetrahedra's keep-off rule, and
// move their surfaces; another function's values there would put two zero
// sets on one another).
//
// A class is kept on the bounding box of the nodes where it is known (its
// blocks' nodes and their ghosts), the filling beyond it left to the
// reader (a clamped coordinate): most classes of a map with several faults
// cover a part of the grid (Hamersley's 44 classes: 12 grids' worth).
//
// Classes of one function may have the same values over a region (a fault
// that does not displace the function there, or values filled from the same
// ones): their zero sets would lie on one another, which no exact set can
// part. So each class of a function with several (its `sibling` number
// among them) is tilted by a linear function of its own direction, 1e-8 of
// its spread across the box: coinciding zero sets cross at a small angle
// instead, and its surfaces move by at most 1e-8 of the function's range.
#pragma once

#include "FaultBlocks.h"
#include "LargeBuffer.h"
#include "ModelGrid.h"
#include "CsgTetrahedra.h"
#include "ParallelFor.h"

#include <array>
#include <cstdint>
#include <vector>

namespace geosketch
{
struct FunctionClass
{
  /// On a box of the box's nodes only (lo..hi, inclusive, in the box's
  /// node coordinates, x fastest): the bounding box of the nodes where the
  /// class is known; a node beyond takes the value of the box's nearest
  /// node (every coordinate clamped), which is what filling beyond it gives
  /// (CsgFunction::boxed). Empty when the class is known nowhere on the
  /// box (no block of it is there).
  UninitializedLargeVector<double> values;
  std::array<int, 3> lo{ { 0, 0, 0 } }, hi{ { -1, -1, -1 } };
  /// The tilt, added where the values are read (CsgFunction::tilt, step);
  /// a class known over the whole box (dense) has it in its values, and
  /// is read as it is.
  std::array<double, 3> tilt{ { 0, 0, 0 } }, step{ { 0, 0, 0 } };
  bool dense = false;
  double spread = -1.0; // the largest value less the smallest
  /// The least and greatest value per brick (CsgBricks), for the bricks
  /// that meet the box.
  std::vector<double> brickLeast, brickGreatest;
  std::array<int, 3> brickLo{ { 0, 0, 0 } }, brickHi{ { -1, -1, -1 } };
  std::uint64_t uid = 0; // its identity (RockMesher)

  /// As csgTetrahedra reads it, with this scale and shift.
  CsgFunction function(double scale, double shift) const;
};

/// Where a function's values come from: at every node as in the node's
/// own block (`own`, the whole grid's numbering), and per block at its
/// ghosts (`atGhosts[b]`, in the order of FaultBlocks::ghosts[b]; null for
/// a function without ghosts, the cut).
struct FunctionSource
{
  const double* own = nullptr;
  std::vector<const std::vector<double>*> atGhosts;
};

/// The class of the function whose blocks agree with `classMask` on the
/// faults of `dependence`. `sibling`: its place among several classes of
/// the function, or -1 when it is the function's only class (not tilted).
/// Throws std::runtime_error for values that are not finite.
FunctionClass makeFunctionClass(const ModelGrid& grid, const FaultBlocks& blocks, const FunctionSource& source,
  std::uint64_t dependence, std::uint64_t classMask, int sibling, const ParallelFor& parallel);

/// Fills the NaN values of a grid array (as the class values beyond their
/// blocks are filled); `unknown` where nothing is known.
void fillUnknown(UninitializedLargeVector<double>& values, const GridGeometry& grid, double unknown, const ParallelFor& parallel);
}
