// The terms of each rock's CSG set (RockSolids.h): in each fault block a
// rock is the intersection of half-spaces sign * (value - offset) >= 0 of
//   f_s - v_a           (above the rock's base; not for the oldest rock),
//   v_{a+1} - f_s       (below the next rock's base; not for the youngest),
//   v_0(t) - f_t        (outside every younger series t),
//   the box's planes    (coordinates),
//   -c                  (the kept side of a cut c, when there is one),
// and of its side of every fault (added per block by the mesher).
#pragma once

#include "GeologicModel.h"

#include <vector>

namespace geosketch
{
/// One term: sign * (value - offset), the value a series function, a fault
/// function, a coordinate or the cut.
struct RockTerm
{
  enum Kind
  {
    Series,
    Fault,
    Coordinate,
    Cut
  } kind;
  int index;  // series, fault (into faults()) or axis
  double sign;
  double offset;
};

/// Per rock of the model, its terms (empty for a rock whose series was not
/// built). Throws std::invalid_argument for a rock with more than 64 terms
/// in a fault block (its own but the box's, and a side of every fault).
std::vector<std::vector<RockTerm>> rockTerms(const GeologicModel& model, bool cut);

/// The faults a term's function depends on, as a mask over faults(): the
/// younger faults for a fault, the faults that displace it for a series.
std::uint64_t termDependence(const GeologicModel& model, const RockTerm& term);
}
