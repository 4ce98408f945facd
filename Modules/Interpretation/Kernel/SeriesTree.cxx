#include "SeriesTree.h"

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <utility>

namespace geosketch
{
SeriesTree buildSeriesTree(const SeriesRelations& relations, const std::vector<std::string>& rockNames)
{
  const int n = static_cast<int>(relations.size());
  if (relations.unconformity.size() != relations.size() || relations.rocks.size() != relations.size())
    throw std::invalid_argument("series tree: relations of different sizes");
  for (int s = 0; s < n; ++s)
  {
    for (int o : relations.overlies[static_cast<std::size_t>(s)])
      if (o < 0 || o >= n)
        throw std::invalid_argument("series tree: series " + std::to_string(s) + " overlies a series that is not there");
    for (int r : relations.rocks[static_cast<std::size_t>(s)])
      if (r < 0 || static_cast<std::size_t>(r) >= rockNames.size())
        throw std::invalid_argument("series tree: series " + std::to_string(s) + " has a rock without a name");
  }
  const std::vector<std::set<int>>& overlies = relations.overlies;
  const std::vector<int>& unconformity = relations.unconformity;
  const std::vector<std::set<int>>& rocks = relations.rocks;
  SeriesTree t;
  // depth = length of the longest chain of series below; the parent is the
  // deepest series a series overlies. Cycles are contradictions: broken.
  std::vector<int> depth(n, -1), state(n, 0), parent(n, -1);
  std::function<int(int)> visit = [&](int s) -> int
  {
    if (state[s] == 2)
      return depth[s];
    state[s] = 1;
    int best = -1;
    for (int o : overlies[s])
    {
      if (state[o] == 1)
      {
        t.errors.push_back("contradictory unconformities: two series each overlie the other");
        continue;
      }
      const int d = visit(o);
      if (d > best || (d == best && parent[s] > o))
      {
        best = d;
        parent[s] = o;
      }
    }
    depth[s] = best + 1;
    state[s] = 2;
    return depth[s];
  };
  for (int s = 0; s < n; ++s)
    visit(s);

  std::vector<std::vector<int>> children(n);
  std::vector<int> roots;
  for (int s = 0; s < n; ++s)
  {
    if (rocks[s].empty())
      continue;
    if (parent[s] < 0)
      roots.push_back(s);
    else
      children[parent[s]].push_back(s);
  }
  auto firstRock = [&](int s) { return rocks[s].empty() ? 1 << 30 : *rocks[s].begin(); };
  std::sort(roots.begin(), roots.end(), [&](int a, int b) { return firstRock(a) < firstRock(b); });
  for (auto& c : children)
    std::sort(c.begin(), c.end(),
      [&](int a, int b)
      {
        return std::make_pair(unconformity[a], firstRock(a)) <
          std::make_pair(unconformity[b], firstRock(b));
      });
  std::vector<int> order = roots;
  for (std::size_t i = 0; i < order.size(); ++i)
    for (int c : children[order[i]])
      order.push_back(c);
  for (std::size_t i = 0; i < order.size(); ++i)
    t.publicId[order[i]] = static_cast<int>(i);
  for (int s : order)
  {
    SeriesNode node;
    node.id = t.publicId[s];
    for (int r : rocks[s])
      node.rocks.push_back(rockNames[r]);
    if (parent[s] >= 0)
      node.parent = t.publicId[parent[s]];
    if (unconformity[s] >= 0)
      node.unconformity = unconformity[s];
    t.nodes.push_back(std::move(node));
  }
  return t;
}
}
