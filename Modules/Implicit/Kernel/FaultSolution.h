// One fault of a geologic model solved: its surface (an HBRBF through its
// trace and dip, FaultSurface.h), its constraints first carried back through
// the younger faults, and its displacement (FaultDisplacement.h). Pure: the
// same structure, frame, throw and younger faults give the same fault.
#pragma once

#include "FaultDisplacement.h"
#include "GeologicModel.h"

#include <optional>
#include <string>
#include <vector>

namespace geosketch
{
/// "normal-fault (structure 3)": how messages name a fault.
std::string faultLabel(const Structure& fault, int index);

struct FaultSolution
{
  bool built = false;
  FaultDisplacement fault;
  FaultModelReport report; // message: why it was not built
};

/// Solves fault structure `index` of `document` with throw `throwValue`,
/// restored through `younger` (the younger faults, youngest first); with
/// `useProfile`, the structure's throw profile, when it has one, gives the
/// throw at each depth instead. Never throws: a fault that cannot be built
/// says why in report.message.
FaultSolution solveFault(const MapDocument& document, int index, double throwValue,
  const std::vector<FaultDisplacement>& younger, bool useProfile = true);

/// The throw of fault structure `index`: its own, else the default.
double faultThrow(const MapDocument& document, int index);

/// The faults of the document, youngest first, each restored through the
/// younger ones; throws[k] overrides the throw of structure k when set.
struct BuiltFaults
{
  std::vector<FaultDisplacement> faults; // youngest first
  std::vector<int> structureOf;          // structure index of each
  std::vector<FaultModelReport> reports; // in document order
};

/// Every fault of the document; `errors` gets one line per fault left out.
BuiltFaults buildFaults(const MapDocument& document, const std::vector<std::optional<double>>& throws,
  std::vector<std::string>& errors);
}
