#include "LoopImport.h"

#include "CsvTable.h"
#include "DocumentError.h"
#include "GempyImport.h"
#include "ImportGeometry.h"
#include "TextFile.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace geosketch
{
namespace
{
std::string join(const std::string& dir, const std::string& file)
{
  return dir.empty() || dir.back() == '/' ? dir + file : dir + "/" + file;
}

bool exists(const std::string& path)
{
  std::ifstream f(path);
  return bool(f);
}

/// bbox.csv: "origin, x, y, z" and "maximum, x, y, z" (no header).
void readBox(const std::string& path, Point3& lo, Point3& hi)
{
  const std::string text = readTextFile(path);
  std::istringstream in(text);
  std::string line;
  bool haveLo = false, haveHi = false;
  std::size_t number = 0;
  while (std::getline(in, line))
  {
    ++number;
    std::vector<std::string> f;
    std::string part;
    std::istringstream fields(line);
    while (std::getline(fields, part, ','))
      f.push_back(trimBlanks(part));
    if (f.empty() || f[0].empty())
      continue;
    if (f.size() != 4)
      throw DocumentError(path, "line " + std::to_string(number), "expected \"origin|maximum, x, y, z\"");
    Point3 p;
    for (int k = 0; k < 3; ++k)
    {
      char* end = nullptr;
      p(k) = std::strtod(f[static_cast<std::size_t>(k + 1)].c_str(), &end);
      if (f[static_cast<std::size_t>(k + 1)].empty() || *end != '\0' || !std::isfinite(p(k)))
        throw DocumentError(path, "line " + std::to_string(number), "expected a number, found \"" +
            f[static_cast<std::size_t>(k + 1)] + "\"");
    }
    if (f[0] == "origin")
    {
      lo = p;
      haveLo = true;
    }
    else if (f[0] == "maximum")
    {
      hi = p;
      haveHi = true;
    }
  }
  if (!haveLo || !haveHi)
    throw DocumentError(path, "", "needs an \"origin\" row and a \"maximum\" row");
  if (!(lo.array() < hi.array()).all())
    throw DocumentError(path, "", "the maximum must lie above the origin in x, y and z");
}
}

MapDocument importLoop(const std::string& dir, bool withFaults, std::vector<std::string>* warnings)
{
  MapDocument doc;
  Point3 lo, hi;
  readBox(join(dir, "bbox.csv"), lo, hi);
  doc.map.bounds = { lo.x(), lo.y(), hi.x(), hi.y() };
  doc.map.bottom = lo.z();
  doc.map.top = hi.z();

  // The column: groups in the order they come (youngest first), units youngest first.
  const CsvTable order = CsvTable::read(join(dir, "stratigraphic_order.csv"));
  const int groupColumn = order.requireColumn({ "group" });
  const int unitColumn = order.requireColumn({ "unit name", "unit", "name" });
  std::vector<std::string> groupNames;
  std::map<std::string, std::vector<std::string>> groups; // youngest first
  std::set<std::string> units;
  for (std::size_t r = 0; r < order.rows(); ++r)
  {
    const std::string g = order.text(r, groupColumn), u = order.text(r, unitColumn);
    if (u.empty())
      throw DocumentError(order.name(), order.where(r, unitColumn), "an empty unit name");
    if (!units.insert(u).second)
      throw DocumentError(order.name(), order.where(r, unitColumn), "unit \"" + u + "\" is listed twice");
    if (!groups.count(g))
      groupNames.push_back(g);
    groups[g].push_back(u);
  }
  if (units.empty())
    throw DocumentError(order.name(), "", "no units");
  std::string basement = "basement";
  while (units.count(basement))
    basement += "_";
  doc.map.baseRock = basement;
  for (std::size_t k = groupNames.size(); k-- > 0;)
  {
    ColumnSeries c;
    c.series = "group " + groupNames[k];
    if (k + 1 == groupNames.size())
      c.rocks.push_back(basement);
    const auto& g = groups[groupNames[k]];
    c.rocks.insert(c.rocks.end(), g.rbegin(), g.rend());
    if (k + 1 < groupNames.size())
      c.overlies = "group " + groupNames[k + 1];
    doc.column.push_back(c);
  }

  // Thicknesses and the legend.
  std::map<std::string, double> thickness;
  const std::string thicknessPath = join(dir, "stratigraphic_thickness.csv");
  if (exists(thicknessPath))
  {
    const CsvTable t = CsvTable::read(thicknessPath);
    const int value = t.requireColumn({ "thickness" });
    const int name = value == 0 ? 1 : 0;
    for (std::size_t r = 0; r < t.rows(); ++r)
    {
      const double v = t.number(r, value);
      if (!(v > 0))
        throw DocumentError(t.name(), t.where(r, value), "a thickness must be positive");
      if (!units.count(t.text(r, name)) && warnings)
        warnings->push_back(t.name() + ": unit \"" + t.text(r, name) + "\" is not in the stratigraphic order");
      thickness[t.text(r, name)] = v;
    }
  }
  for (const auto& c : doc.column)
    for (const auto& r : c.rocks)
    {
      RockLegend l;
      l.name = r;
      if (thickness.count(r))
        l.thickness = thickness[r];
      doc.rocks.push_back(l);
    }

  // Observations.
  {
    const CsvTable t = CsvTable::read(join(dir, "contacts.csv"));
    const int x = t.requireColumn({ "X" }), y = t.requireColumn({ "Y" }), z = t.requireColumn({ "Z" }),
              n = t.requireColumn({ "name", "formation", "unit" });
    for (std::size_t r = 0; r < t.rows(); ++r)
    {
      if (!units.count(t.text(r, n)))
        throw DocumentError(t.name(), t.where(r, n), "unit \"" + t.text(r, n) + "\" is not in the stratigraphic order");
      doc.contactObservations.push_back({ Point3(t.number(r, x), t.number(r, y), t.number(r, z)), t.text(r, n) });
    }
  }
  {
    const CsvTable t = CsvTable::read(join(dir, "stratigraphic_orientations.csv"));
    const int x = t.requireColumn({ "X" }), y = t.requireColumn({ "Y" }), z = t.requireColumn({ "Z" }),
              n = t.requireColumn({ "formation", "name", "unit" });
    const int az = t.requireColumn({ "azimuth", "dipdir", "dip_direction" }), dip = t.requireColumn({ "dip" });
    const int pol = t.column({ "polarity" });
    for (std::size_t r = 0; r < t.rows(); ++r)
    {
      if (!units.count(t.text(r, n)))
        throw DocumentError(t.name(), t.where(r, n), "unit \"" + t.text(r, n) + "\" is not in the stratigraphic order");
      OrientationObservation o;
      o.position = Point3(t.number(r, x), t.number(r, y), t.number(r, z));
      o.rock = t.text(r, n);
      const double polarity = pol >= 0 ? t.number(r, pol) : 1.0;
      dipOfNormal(gempyPole(t.number(r, az), t.number(r, dip), polarity < 0 ? -1.0 : 1.0), o.dip, o.dipDirection);
      doc.orientationObservations.push_back(o);
    }
  }

  if (withFaults)
  {
    const CsvTable locations = CsvTable::read(join(dir, "fault_locations.csv"));
    const CsvTable normals = CsvTable::read(join(dir, "fault_orientations.csv"));
    const CsvTable displacement = CsvTable::read(join(dir, "fault_displacement.csv"));
    std::vector<std::string> names;
    std::map<std::string, double> throws;
    {
      const int f = displacement.requireColumn({ "Fault", "fault", "feature_name" });
      const int d = displacement.requireColumn({ "displacement" });
      for (std::size_t r = 0; r < displacement.rows(); ++r)
      {
        names.push_back(displacement.text(r, f));
        throws[displacement.text(r, f)] = std::abs(displacement.number(r, d));
      }
    }
    std::map<std::string, std::vector<Point3>> points;
    {
      const CsvTable& t = locations;
      const int x = t.requireColumn({ "X" }), y = t.requireColumn({ "Y" }), z = t.requireColumn({ "Z" }),
                n = t.requireColumn({ "feature_name" });
      for (std::size_t r = 0; r < t.rows(); ++r)
      {
        points[t.text(r, n)].push_back(Point3(t.number(r, x), t.number(r, y), t.number(r, z)));
        if (!throws.count(t.text(r, n)))
        {
          names.push_back(t.text(r, n));
          throws[t.text(r, n)] = -1.0;
        }
      }
    }
    std::map<std::string, Eigen::Vector3d> normal;
    {
      const CsvTable& t = normals;
      const int gx = t.requireColumn({ "gx" }), gy = t.requireColumn({ "gy" }), gz = t.requireColumn({ "gz" }),
                n = t.requireColumn({ "feature_name" });
      for (std::size_t r = 0; r < t.rows(); ++r)
      {
        Eigen::Vector3d g(t.number(r, gx), t.number(r, gy), t.number(r, gz));
        if (!(g.norm() > 0))
          throw DocumentError(t.name(), "line " + std::to_string(t.line(r)), "a zero fault normal");
        g.normalize();
        if (g.z() < 0)
          g = -g;
        auto it = normal.find(t.text(r, n));
        if (it == normal.end())
          normal[t.text(r, n)] = g;
        else
          it->second += g;
      }
    }
    // Time order from the abutting pairs: "A, B" puts A after (younger than) B.
    const std::string edgesPath = join(dir, "fault_edges.txt");
    if (exists(edgesPath))
    {
      std::istringstream in(readTextFile(edgesPath));
      std::string line;
      std::vector<std::pair<std::string, std::string>> edges;
      while (std::getline(in, line))
      {
        const auto comma = line.find(',');
        if (comma == std::string::npos)
          continue;
        edges.emplace_back(trimBlanks(line.substr(0, comma)), trimBlanks(line.substr(comma + 1)));
      }
      // Stable topological sort: repeatedly move a fault after the one it abuts.
      for (std::size_t pass = 0; pass < names.size(); ++pass)
        for (const auto& [younger, older] : edges)
        {
          auto y = std::find(names.begin(), names.end(), younger);
          auto o = std::find(names.begin(), names.end(), older);
          if (y != names.end() && o != names.end() && y < o)
          {
            const std::string moved = *y;
            names.erase(y);
            names.insert(std::find(names.begin(), names.end(), older) + 1, moved);
          }
        }
    }
    for (const auto& name : names)
    {
      if (!normal.count(name))
        throw DocumentError(normals.name(), "", "fault \"" + name + "\" has no orientation");
      const auto& pts = points[name];
      if (pts.empty())
        throw DocumentError(locations.name(), "", "fault \"" + name + "\" has no location");
      const Eigen::Vector3d n = normal[name].normalized();
      Structure st;
      // Points near the surface (the upper half of the model) carry the trace.
      const double middle = 0.5 * (doc.map.top + doc.map.bottom);
      std::vector<Point3> surface;
      for (const auto& p : pts)
        if (p.z() > middle)
          surface.push_back(p);
      if (surface.empty())
        surface = pts;
      Point3 centre = Point3::Zero();
      for (const auto& p : surface)
        centre += p;
      centre /= double(surface.size());
      try
      {
        st = faultFromPlane(centre, n, doc.map);
      }
      catch (const std::invalid_argument& e)
      {
        throw DocumentError(normals.name(), "", "fault \"" + name + "\": " + e.what());
      }
      // The trace: every surface point carried up the dip to the map top,
      // in order along the strike (the straight trace of the plane when
      // fewer than two points).
      if (surface.size() >= 2)
      {
        const double h = std::hypot(n.x(), n.y());
        const Point2 m(n.x() / h, n.y() / h), strike(-m.y(), m.x());
        std::vector<Point2> trace;
        for (const auto& p : surface)
          trace.push_back(Point2(p.x(), p.y()) - m * ((doc.map.top - p.z()) * n.z() / h));
        std::sort(trace.begin(), trace.end(),
          [&](const Point2& a, const Point2& b) { return a.dot(strike) < b.dot(strike); });
        trace.erase(std::unique(trace.begin(), trace.end(),
                      [](const Point2& a, const Point2& b) { return (a - b).norm() < 1e-9; }),
          trace.end());
        if (trace.size() >= 2)
          st.trace = trace;
      }
      if (throws[name] >= 0)
        st.throwValue = throws[name];
      doc.structures.push_back(st);
    }
    inferThrows(doc, warnings);
  }
  return doc;
}
}
