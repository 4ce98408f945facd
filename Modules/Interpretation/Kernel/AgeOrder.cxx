#include "AgeOrder.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace geosketch
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

Point2 azimuthVector(double degrees)
{
  const double a = degrees * Pi / 180.0;
  return Point2(std::sin(a), std::cos(a));
}

/// Adds the constraint between the rock at p and the first rock change along
/// dir: `outwardYounger` says whether that rock is younger.
void probe(const ContactGraph& graph, const ContactGraph::Location& here, const Point2& p,
  const Point2& dir, bool outwardYounger, int structure, std::vector<AgeConstraint>& out)
{
  const auto crossing = graph.firstCrossing(p, dir);
  if (!crossing || crossing->mapBoundary || crossing->unconformity ||
    crossing->series != here.series || crossing->rock == here.rock)
    return;
  AgeConstraint c;
  c.series = here.series;
  c.structure = structure;
  c.older = outwardYounger ? here.rock : crossing->rock;
  c.younger = outwardYounger ? crossing->rock : here.rock;
  out.push_back(std::move(c));
}

/// Sample points along the parts of the trace inside the map: every 1/200 of
/// the map's diagonal, and never more than MaximumTraceSamples in all.
Polyline2 sampleTrace(const Polyline2& trace, const Box2& box)
{
  constexpr double MaximumTraceSamples = 2000.0;
  std::vector<std::pair<Point2, Point2>> inside;
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < trace.size(); ++i)
  {
    double t0, t1;
    const Point2 a = trace[i], b = trace[i + 1];
    if (a != b && clipSegment(box, a, b, t0, t1) && t0 < t1)
    {
      inside.emplace_back(a + t0 * (b - a), a + t1 * (b - a));
      length += (t1 - t0) * (b - a).norm();
    }
  }
  const double spacing = std::max(box.diagonal() / 200.0, length / MaximumTraceSamples);
  // Samples at arc lengths spacing/2, 3 spacing/2, ... along the clipped parts.
  Polyline2 out;
  double start = 0.0, next = 0.5 * std::min(spacing, length);
  for (const auto& [a, b] : inside)
  {
    const double segment = (b - a).norm();
    for (; next <= start + segment; next += spacing)
      out.push_back(a + (b - a) * ((next - start) / segment));
    start += segment;
  }
  return out;
}
}

std::vector<AgeConstraint> ageConstraints(const ContactGraph& graph, const std::vector<Structure>& structures,
  std::vector<std::string>* warnings, const std::vector<std::string>* names)
{
  std::vector<AgeConstraint> out;
  const Box2& box = graph.bounds();
  auto nameOf = [&](std::size_t s)
  { return names && s < names->size() ? (*names)[s] : "structure " + std::to_string(s); };
  for (std::size_t s = 0; s < structures.size(); ++s)
  {
    const Structure& st = structures[s];
    const int index = static_cast<int>(s);
    switch (st.type)
    {
      case StructureType::DipStrike:
      {
        const auto here = graph.locate(st.at);
        if (!here)
        {
          if (warnings)
            warnings->push_back(nameOf(s) + " (dip-strike) lies outside the map");
          break;
        }
        if (st.dip <= 0.0)
          break; // horizontal beds: no direction to read
        const Point2 d = azimuthVector(st.dipDirection);
        probe(graph, *here, st.at, d, true, index, out);
        probe(graph, *here, st.at, -d, false, index, out);
        break;
      }
      case StructureType::Anticline:
      case StructureType::Syncline:
      {
        // Oldest (anticline) or youngest (syncline) in the core: from the
        // trace outwards the rocks get younger (anticline) or older.
        const bool outwardYounger = st.type == StructureType::Anticline;
        const Polyline2 samples = sampleTrace(st.trace, box);
        bool inside = false;
        for (std::size_t k = 0; k < samples.size(); ++k)
        {
          const auto here = graph.locate(samples[k]);
          if (!here)
            continue;
          inside = true;
          // The trace's direction at this sample.
          std::size_t seg = 0;
          double best = std::numeric_limits<double>::infinity();
          for (std::size_t i = 0; i + 1 < st.trace.size(); ++i)
          {
            const Point2 a = st.trace[i], b = st.trace[i + 1];
            const double t = std::clamp((samples[k] - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
            const double dist = (a + t * (b - a) - samples[k]).norm();
            if (dist < best)
            {
              best = dist;
              seg = i;
            }
          }
          const Point2 tangent = (st.trace[seg + 1] - st.trace[seg]).normalized();
          const Point2 normal(-tangent.y(), tangent.x());
          probe(graph, *here, samples[k], normal, outwardYounger, index, out);
          probe(graph, *here, samples[k], -normal, outwardYounger, index, out);
        }
        if (!inside && warnings)
          warnings->push_back(nameOf(s) + " (" + structureTypeName(st.type) +
            ") lies outside the map");
        break;
      }
      case StructureType::Dome:
      case StructureType::Basin:
      {
        const auto here = graph.locate(st.at);
        if (!here)
        {
          if (warnings)
            warnings->push_back("structure " + std::to_string(s) + " (" +
              structureTypeName(st.type) + ") lies outside the map");
          break;
        }
        const bool outwardYounger = st.type == StructureType::Dome;
        for (int k = 0; k < 16; ++k)
          probe(graph, *here, st.at, azimuthVector(k * 22.5 + 3.7), outwardYounger, index, out);
        break;
      }
      case StructureType::NormalFault:
      case StructureType::ReverseFault:
        break; // faults displace; they do not order rocks
    }
  }
  return out;
}

SeriesAgeOrder orderSeries(const std::vector<std::string>& rocks,
  const std::vector<std::pair<std::string, std::string>>& neighbours,
  const std::vector<AgeConstraint>& constraints)
{
  SeriesAgeOrder result;
  result.rocks = rocks;
  if (rocks.size() <= 1)
  {
    result.ordered = true;
    return result;
  }
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < rocks.size(); ++i)
    index[rocks[i]] = static_cast<int>(i);
  const int n = static_cast<int>(rocks.size());
  std::vector<std::set<int>> adjacent(n);
  for (const auto& [a, b] : neighbours)
  {
    auto ia = index.find(a), ib = index.find(b);
    if (ia == index.end() || ib == index.end())
      continue;
    adjacent[ia->second].insert(ib->second);
    adjacent[ib->second].insert(ia->second);
  }
  std::vector<std::pair<int, int>> votes; // older, younger
  for (const auto& c : constraints)
  {
    auto io = index.find(c.older), iy = index.find(c.younger);
    if (io != index.end() && iy != index.end() && io->second != iy->second)
      votes.emplace_back(io->second, iy->second);
  }
  auto list = [&](const std::vector<int>& ids)
  {
    std::string s;
    for (int i : ids)
      s += (s.empty() ? "" : ", ") + rocks[i];
    return s;
  };
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i)
    all[i] = i;
  if (votes.empty())
  {
    result.message = "no structure decides the age order of " + list(all);
    return result;
  }

  // Is the adjacency a simple path through all rocks?
  std::vector<int> path;
  {
    int ends = 0, start = -1;
    bool simple = true;
    for (int i = 0; i < n; ++i)
    {
      if (adjacent[i].size() > 2 || adjacent[i].empty())
        simple = false;
      if (adjacent[i].size() == 1)
      {
        ++ends;
        if (start < 0)
          start = i;
      }
    }
    if (simple && ends == 2)
    {
      std::vector<bool> seen(n, false);
      int prev = -1, cur = start;
      while (cur >= 0 && !seen[cur])
      {
        seen[cur] = true;
        path.push_back(cur);
        int next = -1;
        for (int m : adjacent[cur])
          if (m != prev && !seen[m])
            next = m;
        prev = cur;
        cur = next;
      }
      if (static_cast<int>(path.size()) != n)
        path.clear();
    }
  }

  if (!path.empty())
  {
    std::vector<int> position(n);
    for (int i = 0; i < n; ++i)
      position[path[i]] = i;
    int forward = 0, backward = 0;
    for (const auto& [o, y] : votes)
      (position[o] < position[y] ? forward : backward)++;
    if (forward == backward)
    {
      result.contradictory = true;
      result.message = "the structures contradict each other on the order of " + list(path) +
        " (" + std::to_string(forward) + " against " + std::to_string(backward) + ")";
      return result;
    }
    if (backward > forward)
      std::reverse(path.begin(), path.end());
    result.ordered = true;
    result.rocks.clear();
    for (int i : path)
      result.rocks.push_back(rocks[i]);
    const int against = std::min(forward, backward);
    if (against > 0)
      result.message = std::to_string(against) + " of " + std::to_string(forward + backward) +
        " structural observations disagree with the order chosen";
    return result;
  }

  // General case: net votes between pairs, then a unique topological order.
  std::map<std::pair<int, int>, int> net;
  for (const auto& [o, y] : votes)
  {
    if (o < y)
      ++net[{ o, y }];
    else
      --net[{ y, o }];
  }
  std::vector<std::set<int>> younger(n);
  std::vector<int> indegree(n, 0);
  for (const auto& [pair, v] : net)
  {
    if (v == 0)
      continue;
    const int o = v > 0 ? pair.first : pair.second;
    const int y = v > 0 ? pair.second : pair.first;
    if (younger[o].insert(y).second)
      ++indegree[y];
  }
  std::vector<int> order;
  std::vector<bool> done(n, false);
  for (int step = 0; step < n; ++step)
  {
    std::vector<int> ready;
    for (int i = 0; i < n; ++i)
      if (!done[i] && indegree[i] == 0)
        ready.push_back(i);
    if (ready.empty())
    {
      result.contradictory = true;
      std::vector<int> rest;
      for (int i = 0; i < n; ++i)
        if (!done[i])
          rest.push_back(i);
      result.message = "the structures contradict each other (a cycle among " + list(rest) + ")";
      return result;
    }
    if (ready.size() > 1)
    {
      result.message = "no structure decides between " + list(ready);
      return result;
    }
    const int r = ready.front();
    done[r] = true;
    order.push_back(r);
    for (int y : younger[r])
      --indegree[y];
  }
  result.ordered = true;
  result.rocks.clear();
  for (int i : order)
    result.rocks.push_back(rocks[i]);
  return result;
}
}
