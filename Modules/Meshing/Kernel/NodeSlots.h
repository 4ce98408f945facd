// A set of grid nodes with a place each, found in constant time (open
// addressing): a fault block's ghosts (the nodes of other blocks next to
// it) are looked up for every sample near a fault (a binary search over
// them cost 3-6% of a 50x50x18 build).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace geosketch
{
/// Node nodes[k] has place k.
class NodeSlots
{
public:
  NodeSlots() = default;
  explicit NodeSlots(const std::vector<std::size_t>& nodes)
  {
    int bits = 4;
    while ((std::size_t(1) << bits) < 2 * nodes.size())
      ++bits;
    Shift = 64 - bits;
    Table.assign(std::size_t(1) << bits, Entry{});
    for (std::size_t k = 0; k < nodes.size(); ++k)
    {
      std::size_t h = home(nodes[k]);
      while (Table[h].node != Empty)
        h = (h + 1) & (Table.size() - 1);
      Table[h] = { nodes[k], k };
    }
  }
  /// Node p's place, or -1.
  std::ptrdiff_t find(std::size_t p) const
  {
    if (Table.empty())
      return -1;
    for (std::size_t h = home(p);; h = (h + 1) & (Table.size() - 1))
    {
      if (Table[h].node == p)
        return static_cast<std::ptrdiff_t>(Table[h].slot);
      if (Table[h].node == Empty)
        return -1;
    }
  }

private:
  static constexpr std::size_t Empty = ~std::size_t(0);
  struct Entry
  {
    std::size_t node = Empty, slot = 0;
  };
  std::size_t home(std::size_t p) const { return static_cast<std::size_t>((std::uint64_t(p) * 0x9E3779B97F4A7C15ull) >> Shift); }
  int Shift = 60;
  std::vector<Entry> Table;
};

}
