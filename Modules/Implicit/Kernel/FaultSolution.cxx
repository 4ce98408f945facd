#include "FaultSolution.h"

#include "FaultSurface.h"

#include <exception>

namespace geosketch
{
std::string faultLabel(const Structure& st, int index)
{
  return std::string(structureTypeName(st.type)) + " (structure " + std::to_string(index) + ")";
}

double faultThrow(const MapDocument& doc, int index)
{
  const Structure& st = doc.structures.at(static_cast<std::size_t>(index));
  return st.throwValue ? *st.throwValue : doc.defaultThrow();
}

FaultSolution solveFault(const MapDocument& doc, int k, double throwValue, const std::vector<FaultDisplacement>& younger,
  bool useProfile)
{
  FaultSolution out;
  const Structure& st = doc.structures.at(static_cast<std::size_t>(k));
  out.report.structure = k;
  out.report.throwValue = throwValue;
  try
  {
    FaultConstraints c = faultConstraints(st, doc.map, doc.map.bounds.diagonal() / 20.0, k);
    for (const auto& y : younger)
    {
      for (auto& v : c.values)
        v.position = y.restore(v.position);
      for (auto& g : c.gradients)
        g.position = y.restore(g.position);
    }
    Hbrbf surface = Hbrbf::solve(c.values, c.gradients, modelBox(doc.map), 1e-9, &out.report.solve);
    out.fault = FaultDisplacement(st, doc.map, std::move(surface), throwValue,
      useProfile ? st.throwProfile : std::vector<std::array<double, 2>>());
    out.report.built = true;
    out.built = true;
  }
  catch (const std::exception& e)
  {
    std::string why = e.what();
    if (why.rfind("HBRBF: ", 0) == 0)
      why = faultLabel(st, k) + ": " + why.substr(7);
    out.report.message = why;
  }
  return out;
}

BuiltFaults buildFaults(const MapDocument& doc, const std::vector<std::optional<double>>& throws,
  std::vector<std::string>& errors)
{
  BuiltFaults out;
  for (int k = static_cast<int>(doc.structures.size()) - 1; k >= 0; --k)
  {
    if (!isFault(doc.structures[static_cast<std::size_t>(k)].type))
      continue;
    const std::optional<double>& given = throws[static_cast<std::size_t>(k)];
    FaultSolution s = solveFault(doc, k, given ? *given : faultThrow(doc, k), out.faults, !given);
    if (s.built)
    {
      out.faults.push_back(std::move(s.fault));
      out.structureOf.push_back(k);
    }
    else
      errors.push_back(s.report.message + "; the fault is left out of the model");
    out.reports.insert(out.reports.begin(), s.report);
  }
  return out;
}
}
