#include "SeriesLabels.h"

#include <utility>

namespace geosketch
{
namespace contacts
{
SeriesLabels::SeriesLabels(int baseRock)
{
  Labels = 1;
  RockSeries[baseRock][0] = 1;
}

void SeriesLabels::relabel(Arrangement& arrangement)
{
  for (auto f = arrangement.faces_begin(); f != arrangement.faces_end(); ++f)
    if (inMap(f))
      f->data().series = -1;
  int next = 0;
  std::vector<Face> stack;
  for (auto f = arrangement.faces_begin(); f != arrangement.faces_end(); ++f)
  {
    if (!inMap(f) || f->data().series >= 0)
      continue;
    f->data().series = next;
    stack.push_back(f);
    while (!stack.empty())
    {
      Face g = stack.back();
      stack.pop_back();
      forBoundary(g,
        [&](Halfedge h)
        {
          const int contact = h->data().contact;
          if (contact < 0 || Unconformities.count(contact))
            return;
          Face n = h->twin()->face();
          if (inMap(n) && n->data().series < 0)
          {
            n->data().series = next;
            stack.push_back(n);
          }
        });
    }
    ++next;
  }
  Labels = next;
  RockSeries.clear();
  for (auto f = arrangement.faces_begin(); f != arrangement.faces_end(); ++f)
    if (inMap(f))
      ++RockSeries[f->data().rock][f->data().series];
}

std::optional<int> SeriesLabels::rockInTwoSeries(int rock) const
{
  for (const auto& [r, series] : RockSeries)
  {
    if (rock >= 0 && r != rock)
      continue;
    int present = 0;
    for (const auto& [label, count] : series)
      present += count > 0 ? 1 : 0;
    if (present > 1)
      return r;
  }
  return std::nullopt;
}

const SeriesTree& SeriesLabels::tree(const Arrangement& arrangement, const std::vector<std::string>& rockNames) const
{
  if (CacheValid)
    return Cache;
  // What the faces say: across each unconformity's closing side, its young
  // series overlies its old one; and the rocks of every series.
  const int n = Labels;
  SeriesRelations relations;
  relations.overlies.resize(static_cast<std::size_t>(n));
  relations.unconformity.assign(static_cast<std::size_t>(n), -1);
  relations.rocks.resize(static_cast<std::size_t>(n));
  for (auto e = arrangement.halfedges_begin(); e != arrangement.halfedges_end(); ++e)
  {
    const int c = e->data().contact;
    if (c < 0 || !e->data().closing || !Unconformities.count(c))
      continue;
    auto young = e->face(), old = e->twin()->face();
    if (!inMap(young) || !inMap(old))
      continue;
    const int y = young->data().series, o = old->data().series;
    if (y == o)
      continue;
    relations.overlies[static_cast<std::size_t>(y)].insert(o);
    int& smallest = relations.unconformity[static_cast<std::size_t>(y)];
    if (smallest < 0 || c < smallest)
      smallest = c;
  }
  for (auto f = arrangement.faces_begin(); f != arrangement.faces_end(); ++f)
    if (inMap(f))
      relations.rocks[static_cast<std::size_t>(f->data().series)].insert(f->data().rock);
  Cache = buildSeriesTree(relations, rockNames);
  CacheValid = true;
  return Cache;
}

int SeriesLabels::publicSeries(const Arrangement& arrangement, const std::vector<std::string>& rockNames, int label) const
{
  const auto& t = tree(arrangement, rockNames);
  auto it = t.publicId.find(label);
  return it == t.publicId.end() ? -1 : it->second;
}
}
}
