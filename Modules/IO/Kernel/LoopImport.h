// LoopStructural / map2loop map tables to a `geosketch-map/1` document (cli.md
// `import loop DIR [--faults]`):
// - bbox.csv (rows "origin, x, y, z" and "maximum, x, y, z") gives the map
//   and the model's top and bottom;
// - stratigraphic_order.csv (group, index in group, unit name; youngest
//   first) gives the column: one series per group, the first group the
//   youngest, each overlying the next; a basement below the oldest unit;
// - contacts.csv (X,Y,Z,name: the base of the named unit) and
//   stratigraphic_orientations.csv (X,Y,Z,azimuth,dip,polarity,formation)
//   become observations; stratigraphic_thickness.csv the legend's thicknesses;
// - with faults: fault_locations.csv (X,Y,Z,...,feature_name) gives each
//   fault's points, fault_orientations.csv (gx,gy,gz, feature_name) its
//   normal, fault_displacement.csv (Fault, displacement) its throw. The
//   trace is the fault's points near the surface carried up the dip to the
//   map top, in order along the strike. fault_edges.txt ("A, B": A abuts
//   B, so A is younger) orders the faults in time.
#pragma once

#include "MapDocument.h"

#include <string>
#include <vector>

namespace geosketch
{
MapDocument importLoop(const std::string& directory, bool faults, std::vector<std::string>* warnings = nullptr);
}
