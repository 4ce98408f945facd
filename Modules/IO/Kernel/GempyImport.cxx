#include "GempyImport.h"

#include "FaultDisplacement.h"
#include "FaultExtent.h"
#include "FaultThrows.h"

#include "SurfaceOrientations.h"

#include "CsvTable.h"
#include "DocumentError.h"
#include "GeologicModel.h"
#include "ImportGeometry.h"
#include "MapInterpretation.h"
#include "PolylineFilters.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace geosketch
{
namespace
{
std::vector<std::string> splitOn(const std::string& s, char c)
{
  std::vector<std::string> out;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, c))
    out.push_back(trimBlanks(part));
  if (!s.empty() && s.back() == c)
    out.push_back("");
  return out;
}

struct Extent
{
  Point3 min = Point3::Constant(std::numeric_limits<double>::infinity());
  Point3 max = Point3::Constant(-std::numeric_limits<double>::infinity());
  void add(const Point3& p)
  {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
};
}

std::vector<std::vector<std::string>> parseColumnOption(const std::string& column)
{
  std::vector<std::vector<std::string>> series;
  std::set<std::string> seen;
  for (const auto& group : splitOn(column, '/'))
  {
    std::vector<std::string> rocks;
    for (const auto& rock : splitOn(group, ','))
    {
      if (rock.empty())
        throw std::invalid_argument("--column \"" + column + "\": an empty rock name");
      if (!seen.insert(rock).second)
        throw std::invalid_argument("--column \"" + column + "\": rock \"" + rock + "\" is named twice");
      rocks.push_back(rock);
    }
    if (rocks.empty())
      throw std::invalid_argument("--column \"" + column + "\": an empty series");
    series.push_back(rocks);
  }
  if (series.empty())
    throw std::invalid_argument("--column is empty");
  return series;
}

/// The horizons a fault's measured throw offsets, and its sense (+1 normal, -1 reverse).
struct MeasuredOffset
{
  std::set<std::string> rocks;
  double sense = 1.0;
};

/// The fault's throw from the horizons measured across it (FaultThrows.h):
/// one horizon gives the throw, several a profile with depth; the sense is
/// that of their sum (a few metres either way on the shallow horizons, noise
/// of their picks, do not outvote 70 m on a deep one). Nothing is set (and
/// no horizon returned) when no horizon is measured.
MeasuredOffset measureThrows(MapDocument& doc, std::size_t structure, const std::string& name, const Point3& centre,
  const Eigen::Vector3d& normal, const std::vector<Point3>& points, std::vector<std::string>* warnings)
{
  MeasuredOffset offset;
  const std::vector<HorizonThrow> horizons = measureFaultThrows(doc, centre, normal, points);
  if (horizons.empty())
    return offset;
  Structure& st = doc.structures.at(structure);
  std::vector<double> values;
  double sum = 0.0;
  for (const HorizonThrow& h : horizons)
  {
    values.push_back(h.measured);
    sum += h.measured;
  }
  const double sense = sum < 0 ? -1.0 : 1.0;
  st.type = sense < 0 ? StructureType::ReverseFault : StructureType::NormalFault;
  std::vector<std::array<double, 2>> profile;
  bool folds = false; // a throw changing faster than the depth
  for (const HorizonThrow& h : horizons)
  {
    const double t = std::max(0.0, sense * h.measured);
    if (!profile.empty() && !(h.z > profile.back()[0]))
      continue; // (two horizons cut the fault at one depth: the first kept)
    folds = folds || (!profile.empty() && !(std::abs(t - profile.back()[1]) < h.z - profile.back()[0]));
    profile.push_back({ h.z, t });
  }
  double largest = 0.0;
  for (const auto& e : profile)
    largest = std::max(largest, e[1]);
  std::ostringstream line;
  line.precision(1);
  line << std::fixed << "fault \"" << name << "\" (structure " << structure << "): ";
  if (profile.size() >= 2 && !folds)
  {
    st.throwProfile = profile;
    st.throwValue = largest;
    line << "throw measured at the fault on " << horizons.size() << " horizons, and taken with depth:";
  }
  else
  {
    // (The median in the fault's sense: of two, their mean.)
    for (double& v : values)
      v *= sense;
    std::sort(values.begin(), values.end());
    const std::size_t m = values.size() / 2;
    st.throwValue = std::max(0.0, values.size() % 2 ? values[m] : 0.5 * (values[m - 1] + values[m]));
    line << "throw " << *st.throwValue << " (the median) measured at the fault on " << horizons.size()
         << (horizons.size() == 1 ? " horizon" : " horizons")
         << (folds ? " (one throw: theirs change faster than the depth between them):" : ":");
  }
  for (const HorizonThrow& h : horizons)
  {
    line << " " << h.rock << " " << std::max(0.0, sense * h.measured) << " m (standard error " << h.error << " m, misfit " << h.misfit << " m) at z " << h.z;
    if (sense * h.measured < 0)
      line << " (measured " << sense * h.measured << ")";
    line << " (" << h.hangingWallPoints << " and " << h.footwallPoints << " points within " << h.band << " m);";
  }
  line << " " << structureTypeName(st.type);
  if (warnings)
    warnings->push_back(line.str());
  offset.sense = sense;
  for (const HorizonThrow& h : horizons)
    if (sense * h.measured > 0)
      offset.rocks.insert(h.rock);
  return offset;
}

/// A fault known by points ends where the horizons it offsets contradict it
/// beyond its points (FaultExtent.h): its trace is cut there, a tip inside
/// the map, where its throw tapers to nothing (FaultDisplacement.h).
void endFault(MapDocument& doc, std::size_t structure, const std::string& name, const Point3& centre,
  const Eigen::Vector3d& normal, const std::vector<Point3>& points, const MeasuredOffset& offset,
  std::vector<std::string>* warnings)
{
  const FaultExtent extent = measureFaultExtent(doc, centre, normal, points, offset.rocks, offset.sense);
  Structure& st = doc.structures.at(structure);
  if (st.trace.size() < 2 || !(extent.before.ends || extent.after.ends))
    return;
  const Point2 strike(extent.strike.x(), extent.strike.y());
  auto along = [&](const Point2& p) { return strike.dot(p - Point2(centre.x(), centre.y())); };
  std::ostringstream line;
  line << std::fixed << std::setprecision(1) << "fault \"" << name << "\" (structure " << structure << "):";
  bool cut = false;
  for (const FaultEnd* end : { &extent.before, &extent.after })
  {
    if (!end->ends)
      continue;
    // The trace is the plane's line on the map's top, along the strike: its
    // end beyond the tip moves back along it to the tip.
    const bool front = (along(st.trace.front()) > along(st.trace.back())) == (end == &extent.after);
    Point2& p = front ? st.trace.front() : st.trace.back();
    const Point2 tip = p + (end->strike - along(p)) * strike;
    const HorizonThrow& h = end->contradiction;
    line << " " << h.rock << " is offset " << std::abs(h.measured) << " m the other way (" << (h.measured > 0 ? "normal" : "reverse")
         << ", standard error " << h.error << " m, misfit " << h.misfit << " m, " << h.hangingWallPoints << " and "
         << h.footwallPoints << " points) " << end->beyond << " m beyond its last point along the strike, ";
    if (isFaultTip(tip, doc.map.bounds))
    {
      p = tip;
      cut = true;
      line << "so it ends there, at (" << tip.x() << ", " << tip.y() << ");";
    }
    else
      line << "but its trace meets the map's top outside the map there, so it runs on;";
  }
  if (cut)
  {
    const double length = polylineLength(st.trace);
    line << " its throw tapers to 0 over the last " << 0.25 * length << " m of its trace (" << length << " m)";
  }
  if (warnings)
    warnings->push_back(line.str());
}

void inferThrows(MapDocument& doc, std::vector<std::string>* warnings)
{
  bool any = false;
  for (const auto& st : doc.structures)
    any = any || (isFault(st.type) && !st.throwValue);
  if (!any)
    return;
  const MapInterpretation interpretation = interpretMap(doc);
  for (const auto& e : inferFaultThrows(doc, interpretation))
  {
    Structure& st = doc.structures[static_cast<std::size_t>(e.structure)];
    if (st.throwValue)
      continue;
    if (!e.estimated)
    {
      if (warnings)
        warnings->push_back("fault (structure " + std::to_string(e.structure) +
          "): no series has data on both sides, so its throw cannot be inferred; the default "
          "throw (10% of the model height) applies");
      continue;
    }
    if (e.signedThrow < 0)
      st.type = st.type == StructureType::NormalFault ? StructureType::ReverseFault : StructureType::NormalFault;
    st.throwValue = std::abs(e.signedThrow);
    if (warnings)
      warnings->push_back("fault (structure " + std::to_string(e.structure) + "): throw " +
        std::to_string(*st.throwValue) + " inferred from " + std::to_string(e.hangingWallPoints) +
        " hanging-wall and " + std::to_string(e.footwallPoints) + " footwall contact points (" +
        structureTypeName(st.type) + ")");
  }
}

MapDocument importGempy(const std::string& pointsPath, const std::string& orientationsPath,
  const GempyImportOptions& options, std::vector<std::string>* warnings)
{
  std::vector<std::vector<std::string>> series;
  try
  {
    series = parseColumnOption(options.column);
  }
  catch (const std::invalid_argument& e)
  {
    throw DocumentError("--column", "", e.what());
  }
  std::map<std::string, int> rockSeries;
  for (std::size_t s = 0; s < series.size(); ++s)
    for (const auto& r : series[s])
      rockSeries[r] = static_cast<int>(s);
  const std::set<std::string> faults(options.faults.begin(), options.faults.end());
  for (const auto& f : faults)
    if (rockSeries.count(f))
      throw DocumentError("--faults", "", "\"" + f + "\" is named both as a rock and as a fault");
  if (rockSeries.count(options.basement))
    throw DocumentError("--basement", "", "the basement \"" + options.basement + "\" is also in the column");

  const CsvTable points = CsvTable::read(pointsPath);
  const CsvTable orientations = CsvTable::read(orientationsPath);
  const std::vector<std::string> surfaceNames = { "surface", "formation", "Formation", "surfaces" };
  auto surfaceOf = [&](const CsvTable& t, std::size_t row, int column)
  {
    const std::string& name = t.text(row, column);
    if (!rockSeries.count(name) && !faults.count(name))
      throw DocumentError(t.name(), t.where(row, column),
        "surface \"" + name + "\" is neither in --column nor in --faults");
    return name;
  };

  MapDocument doc;
  Extent extent;
  std::map<std::string, std::vector<Point3>> faultPoints;
  std::map<std::string, std::vector<std::pair<Point3, Eigen::Vector3d>>> faultPoles;
  {
    const int x = points.requireColumn({ "X" }), y = points.requireColumn({ "Y" }),
              z = points.requireColumn({ "Z" }), s = points.requireColumn(surfaceNames);
    for (std::size_t r = 0; r < points.rows(); ++r)
    {
      const Point3 p(points.number(r, x), points.number(r, y), points.number(r, z));
      const std::string name = surfaceOf(points, r, s);
      extent.add(p);
      if (faults.count(name))
        faultPoints[name].push_back(p);
      else
        doc.contactObservations.push_back({ p, name });
    }
  }
  {
    const CsvTable& t = orientations;
    const int x = t.requireColumn({ "X" }), y = t.requireColumn({ "Y" }), z = t.requireColumn({ "Z" }),
              s = t.requireColumn(surfaceNames);
    const int gx = t.column({ "G_x", "Gx" }), gy = t.column({ "G_y", "Gy" }), gz = t.column({ "G_z", "Gz" });
    const bool poles = gx >= 0 && gy >= 0 && gz >= 0;
    int az = -1, dip = -1, pol = -1;
    if (!poles)
    {
      az = t.requireColumn({ "azimuth" });
      dip = t.requireColumn({ "dip" });
      pol = t.column({ "polarity" });
    }
    for (std::size_t r = 0; r < t.rows(); ++r)
    {
      const Point3 p(t.number(r, x), t.number(r, y), t.number(r, z));
      const std::string name = surfaceOf(t, r, s);
      extent.add(p);
      Eigen::Vector3d g;
      if (poles)
        g = Eigen::Vector3d(t.number(r, gx), t.number(r, gy), t.number(r, gz));
      else
        g = gempyPole(t.number(r, az), t.number(r, dip), pol >= 0 ? t.number(r, pol) : 1.0);
      if (!(g.norm() > 0))
        throw DocumentError(t.name(), "line " + std::to_string(t.line(r)), "the orientation has no direction");
      if (faults.count(name))
      {
        faultPoles[name].push_back({ p, g.normalized() });
        continue;
      }
      OrientationObservation o;
      o.position = p;
      o.rock = name;
      dipOfNormal(g, o.dip, o.dipDirection);
      doc.orientationObservations.push_back(o);
    }
  }
  if (!(extent.min.array() <= extent.max.array()).all() && !options.bounds)
    throw DocumentError(pointsPath, "", "no points: the tables give no extent; pass --bounds");

  // The map frame: --bounds or the data's extent (a flat extent padded).
  Point3 lo = extent.min, hi = extent.max;
  if (options.bounds)
  {
    const auto& b = *options.bounds;
    lo = Point3(b[0], b[1], b[2]);
    hi = Point3(b[3], b[4], b[5]);
    if (!(lo.array() < hi.array()).all())
      throw DocumentError("--bounds", "", "expected xmin,ymin,zmin,xmax,ymax,zmax with each min below its max");
  }
  else
  {
    const double size = std::max((hi - lo).maxCoeff(), 1.0);
    for (int k = 0; k < 3; ++k)
      if (!(hi(k) - lo(k) > 1e-6 * size))
      {
        lo(k) -= 0.05 * size;
        hi(k) += 0.05 * size;
      }
  }
  doc.map.bounds = { lo.x(), lo.y(), hi.x(), hi.y() };
  doc.map.top = hi.z();
  doc.map.bottom = lo.z();
  doc.map.baseRock = options.basement;

  // Column and legend.
  for (std::size_t s = 0; s < series.size(); ++s)
  {
    ColumnSeries c;
    c.series = "series" + std::to_string(s + 1);
    if (s == 0)
      c.rocks.push_back(options.basement);
    c.rocks.insert(c.rocks.end(), series[s].begin(), series[s].end());
    if (s > 0)
      c.overlies = "series" + std::to_string(s);
    doc.column.push_back(c);
  }
  for (const auto& c : doc.column)
    for (const auto& r : c.rocks)
      doc.rocks.push_back({ r, std::nullopt, std::nullopt, std::nullopt });

  // Faults, in the order named (the last is the youngest).
  std::vector<std::pair<Point3, Eigen::Vector3d>> faultPlanes;
  std::vector<std::pair<std::string, std::size_t>> faultStructures; // (name, structure)
  for (const auto& name : options.faults)
  {
    const auto& pts = faultPoints[name];
    const auto& poles = faultPoles[name];
    Point3 centre;
    Eigen::Vector3d normal;
    if (!poles.empty())
    {
      normal = Eigen::Vector3d::Zero();
      for (const auto& [p, g] : poles)
        normal += g.z() < 0 ? -g : g;
      centre = Point3::Zero();
      if (!pts.empty())
      {
        for (const auto& p : pts)
          centre += p;
        centre /= double(pts.size());
      }
      else
      {
        for (const auto& [p, g] : poles)
          centre += p;
        centre /= double(poles.size());
      }
    }
    else if (!fitPlane(pts, centre, normal))
      throw DocumentError(orientationsPath, "",
        "fault \"" + name + "\" has no orientation and fewer than three points off one line: its plane is not known");
    Structure st;
    try
    {
      st = faultFromPlane(centre, normal, doc.map);
    }
    catch (const std::invalid_argument& e)
    {
      throw DocumentError(orientationsPath, "", "fault \"" + name + "\": " + e.what());
    }
    // (Its points on the surface, which follows them; the plane, as trace
    // and dip, beyond them.)
    st.surfacePoints = pts;
    doc.structures.push_back(st);
    faultPlanes.emplace_back(centre, normal);
    faultStructures.emplace_back(name, doc.structures.size() - 1);
    if (warnings && !pts.empty())
    {
      std::ostringstream line;
      line << std::fixed << std::setprecision(1) << "fault \"" << name << "\" (structure " << doc.structures.size() - 1
           << "): its surface fitted to its " << pts.size() << " points (surface_points), and beyond them the plane "
           << (poles.empty() ? "fitted to them" : "of its orientations") << " (dip " << st.dip << ")";
      warnings->push_back(line.str());
    }
  }
  // Dense surfaces (horizons picked from seismic): their local planes as
  // orientations, each fault's walls apart.
  for (const SurfaceOrientationReport& r : addSurfaceOrientations(doc, faultPlanes))
    if (warnings)
    {
      std::ostringstream line;
      line.precision(0);
      line << std::fixed << pointsPath << ": surface \"" << r.rock << "\": " << r.added
           << " orientations inferred from its " << r.points << " points (their local planes, one per " << r.cell
           << " m cell, neighbours within " << r.radius << " m; turned towards the next younger surface " << r.byYounger
           << ", away from the next older " << r.byOlder << ", upwards " << r.upwards << ")";
      warnings->push_back(line.str());
    }
  // Throws measured on the horizons across each fault where the data have
  // them (the rest inferred from the whole series below), and where a
  // fault known by points ends, as the horizons it offsets say.
  for (std::size_t f = 0; f < faultStructures.size(); ++f)
  {
    const auto& [name, structure] = faultStructures[f];
    const MeasuredOffset offset = measureThrows(
      doc, structure, name, faultPlanes[f].first, faultPlanes[f].second, faultPoints[name], warnings);
    endFault(doc, structure, name, faultPlanes[f].first, faultPlanes[f].second, faultPoints[name], offset, warnings);
  }
  inferThrows(doc, warnings);
  return doc;
}
}
