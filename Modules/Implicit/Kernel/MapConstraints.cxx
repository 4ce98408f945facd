#include "MapConstraints.h"

#include "PolylineFilters.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

namespace geosketch
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

struct RockPlace
{
  int series = -1; // index into interpretation.series
  int age = -1;    // -1 when the series is unordered
};

using RockIndex = std::map<std::string, RockPlace>;

RockIndex rockIndex(const MapInterpretation& in)
{
  RockIndex index;
  for (std::size_t s = 0; s < in.series.size(); ++s)
    for (std::size_t a = 0; a < in.series[s].rocks.size(); ++a)
      index[in.series[s].rocks[a]] = { static_cast<int>(s), in.series[s].ordered ? static_cast<int>(a) : -1 };
  return index;
}

int seriesIndexOfId(const MapInterpretation& in, int id)
{
  for (std::size_t s = 0; s < in.series.size(); ++s)
    if (in.series[s].id == id)
      return static_cast<int>(s);
  return -1;
}

/// Horizontal unit vector of an azimuth (degrees clockwise from north).
Point2 azimuthVector(double degrees)
{
  const double a = degrees * Pi / 180.0;
  return { std::sin(a), std::cos(a) };
}

Eigen::Vector3d limbNormal(const Point2& dipToward, double dipDegrees)
{
  const double d = dipDegrees * Pi / 180.0;
  const Point2 m = dipToward.normalized();
  return { std::sin(d) * m.x(), std::sin(d) * m.y(), std::cos(d) };
}
}

Eigen::Vector3d beddingNormal(double dipDegrees, double dipDirectionDegrees)
{
  const Point2 m = azimuthVector(dipDirectionDegrees);
  const double d = dipDegrees * Pi / 180.0;
  return { std::sin(d) * m.x(), std::sin(d) * m.y(), std::cos(d) };
}

std::vector<int> seriesByAge(const MapInterpretation& in, std::vector<int>* rankOut)
{
  const int n = static_cast<int>(in.series.size());
  std::vector<std::vector<int>> children(static_cast<std::size_t>(n));
  std::vector<int> roots;
  for (int s = 0; s < n; ++s)
  {
    const int parent = in.series[s].parent ? seriesIndexOfId(in, *in.series[s].parent) : -1;
    if (parent >= 0 && parent != s)
      children[static_cast<std::size_t>(parent)].push_back(s);
    else
      roots.push_back(s);
  }
  // Breadth-first from the roots: every series comes after its parent.
  std::vector<int> order;
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  std::vector<int> queue = roots;
  for (std::size_t k = 0; k < queue.size(); ++k)
  {
    const int s = queue[k];
    if (seen[static_cast<std::size_t>(s)])
      continue;
    seen[static_cast<std::size_t>(s)] = 1;
    order.push_back(s);
    for (int c : children[static_cast<std::size_t>(s)])
      queue.push_back(c);
  }
  for (int s = 0; s < n; ++s) // parents in a cycle (reported by the interpretation)
    if (!seen[static_cast<std::size_t>(s)])
      order.push_back(s);
  if (rankOut)
  {
    rankOut->assign(static_cast<std::size_t>(n), 0);
    for (int k = 0; k < n; ++k)
      (*rankOut)[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])] = k;
  }
  return order;
}

std::vector<SeriesConstraints> mapConstraints(const MapDocument& doc,
  const MapInterpretation& in, std::vector<std::string>* warnings, double spacing)
{
  std::vector<SeriesConstraints> out(in.series.size());
  for (std::size_t s = 0; s < out.size(); ++s)
    out[s].series = static_cast<int>(s);
  auto warn = [&](const std::string& w)
  {
    if (warnings)
      warnings->push_back(w);
  };
  const RockIndex rocks = rockIndex(in);
  std::vector<int> rank;
  seriesByAge(in, &rank);
  const Box2& bounds = doc.map.bounds;
  const double diagonal = bounds.diagonal();
  if (!(spacing > 0))
    spacing = 0.01 * diagonal;
  const double top = doc.map.top;
  const ContactGraph* graph = in.graph.get();

  auto placeOf = [&](const Point2& p) -> const RockPlace*
  {
    if (!graph)
      return nullptr;
    const auto loc = graph->locate(p);
    if (!loc)
      return nullptr;
    auto it = rocks.find(loc->rock);
    return it == rocks.end() ? nullptr : &it->second;
  };

  // Contacts of the sketch.
  if (graph)
  {
    const double offset = 1e-4 * diagonal;
    for (const auto& curve : graph->contacts())
    {
      const Polyline2 samples = resampleEquidistant(curve.points, spacing);
      for (std::size_t i = 0; i + 1 < samples.size(); ++i)
      {
        const Point2 a = samples[i], b = samples[i + 1];
        const Point2 d = b - a;
        if (d.norm() == 0.0)
          continue;
        const Point2 mid = 0.5 * (a + b);
        const Point2 normal = Point2(-d.y(), d.x()).normalized() * offset;
        const RockPlace* left = placeOf(mid + normal);
        const RockPlace* right = placeOf(mid - normal);
        if (!left || !right || left == right)
          continue;
        const RockPlace* younger = nullptr;
        if (left->series == right->series)
          younger = left->age > right->age ? left : right;
        else
          younger = rank[static_cast<std::size_t>(left->series)] > rank[static_cast<std::size_t>(right->series)]
            ? left : right;
        if (younger->age < 0)
          continue; // unordered: the surface is not known
        if (younger->age == 0 && !in.series[static_cast<std::size_t>(younger->series)].parent)
          continue; // the oldest rock of the root series has no base in the model
        out[static_cast<std::size_t>(younger->series)].points.push_back(
          { Point3(mid.x(), mid.y(), top), younger->age, false });
      }
    }
  }

  // Structures.
  auto addGradient = [&](const Point2& p, const Eigen::Vector3d& n, const std::string& source)
  {
    if (!bounds.contains(p))
      return;
    const RockPlace* place = placeOf(p);
    if (!place)
      return;
    auto& c = out[static_cast<std::size_t>(place->series)];
    c.gradients.push_back({ Point3(p.x(), p.y(), top), n });
    c.gradientSources.push_back(source);
    c.gradientObserved.push_back(false);
  };
  // Half the distance to the nearest contact along a ray, at most 5% of the
  // map diagonal: where a limb's dip is taken for a fold, dome or basin.
  auto limbDistance = [&](const Point2& from, const Point2& direction)
  {
    double d = 0.05 * diagonal;
    if (graph)
      if (const auto hit = graph->firstCrossing(from, direction))
        d = std::min(d, 0.5 * hit->distance);
    return std::max(d, 1e-3 * diagonal);
  };
  for (std::size_t k = 0; k < doc.structures.size(); ++k)
  {
    const Structure& st = doc.structures[k];
    const std::string source =
      k < in.structureNames.size() ? in.structureNames[k] : "structure " + std::to_string(k);
    switch (st.type)
    {
      case StructureType::DipStrike:
        if (!bounds.contains(st.at))
          warn(source + " (dip-strike) lies outside the map and is not used");
        addGradient(st.at, beddingNormal(st.dip, st.dipDirection), source);
        break;
      case StructureType::Anticline:
      case StructureType::Syncline:
      {
        const double away = st.type == StructureType::Anticline ? 1.0 : -1.0;
        double length = 0.0;
        for (std::size_t i = 0; i + 1 < st.trace.size(); ++i)
          length += (st.trace[i + 1] - st.trace[i]).norm();
        const Polyline2 along = resampleEquidistant(st.trace, std::max(length / 8.0, 1e-3 * diagonal));
        for (std::size_t i = 0; i + 1 < along.size(); ++i)
        {
          const Point2 t = along[i + 1] - along[i];
          if (t.norm() == 0.0)
            continue;
          const Point2 q = 0.5 * (along[i] + along[i + 1]);
          const Point2 side = Point2(t.y(), -t.x()).normalized(); // right of the trace
          for (double sign : { 1.0, -1.0 })
          {
            const Point2 dir = sign * side;
            const Point2 p = q + dir * limbDistance(q, dir);
            addGradient(p, limbNormal(away * dir, st.limbDip), source);
          }
        }
        break;
      }
      case StructureType::Dome:
      case StructureType::Basin:
      {
        const double away = st.type == StructureType::Dome ? 1.0 : -1.0;
        addGradient(st.at, Eigen::Vector3d::UnitZ(), source);
        for (int k8 = 0; k8 < 8; ++k8)
        {
          const double a = k8 * Pi / 4.0;
          const Point2 dir(std::cos(a), std::sin(a));
          const Point2 p = st.at + dir * limbDistance(st.at, dir);
          addGradient(p, limbNormal(away * dir, st.limbDip), source);
        }
        break;
      }
      case StructureType::NormalFault:
      case StructureType::ReverseFault:
        break; // faults have their own functions
    }
  }

  // Field data.
  const Box3 box{ Point3(bounds.xmin, bounds.ymin, doc.map.bottom), Point3(bounds.xmax, bounds.ymax, top) };
  auto inBox = [&](const Point3& p)
  {
    const double tol = 1e-9 * diagonal;
    return (p.array() >= box.min.array() - tol).all() && (p.array() <= box.max.array() + tol).all();
  };
  // Points outside the box are told in one line per kind (field data often
  // run past the modelled area).
  std::vector<std::string> outsideContacts, outsideOrientations;
  auto tellOutside = [&](const std::vector<std::string>& where, const char* what)
  {
    if (where.empty())
      return;
    std::string list;
    for (std::size_t k = 0; k < where.size() && k < 5; ++k)
      list += (k ? ", " : "") + where[k];
    if (where.size() > 5)
      list += ", ...";
    warn(std::to_string(where.size()) + " " + what + (where.size() == 1 ? " lies" : " lie") +
      " outside the model box and " + (where.size() == 1 ? "is" : "are") + " not used (" + list + ")");
  };
  for (std::size_t k = 0; k < doc.contactObservations.size(); ++k)
  {
    const auto& o = doc.contactObservations[k];
    const std::string where = "/observations/contacts/" + std::to_string(k);
    auto it = rocks.find(o.rock);
    if (it == rocks.end())
    {
      warn(where + ": rock \"" + o.rock + "\" is in no series; the point is not used");
      continue;
    }
    if (!inBox(o.position))
    {
      outsideContacts.push_back(where);
      continue;
    }
    const RockPlace& place = it->second;
    if (place.age < 0)
      continue;
    if (place.age == 0 && !in.series[static_cast<std::size_t>(place.series)].parent)
    {
      warn(where + ": rock \"" + o.rock +
        "\" is the oldest rock of the oldest series, whose base is not modelled; the point is not used");
      continue;
    }
    out[static_cast<std::size_t>(place.series)].points.push_back({ o.position, place.age, true });
  }
  for (std::size_t k = 0; k < doc.orientationObservations.size(); ++k)
  {
    const auto& o = doc.orientationObservations[k];
    const std::string where = "/observations/orientations/" + std::to_string(k);
    auto it = rocks.find(o.rock);
    if (it == rocks.end())
    {
      warn(where + ": rock \"" + o.rock + "\" is in no series; the orientation is not used");
      continue;
    }
    if (!inBox(o.position))
    {
      outsideOrientations.push_back(where);
      continue;
    }
    auto& c = out[static_cast<std::size_t>(it->second.series)];
    c.gradients.push_back({ o.position, beddingNormal(o.dip, o.dipDirection) });
    c.gradientSources.push_back("orientation " + std::to_string(k));
    c.gradientObserved.push_back(true);
  }
  tellOutside(outsideContacts, "contact observation(s)");
  tellOutside(outsideOrientations, "orientation observation(s)");
  return out;
}
}
