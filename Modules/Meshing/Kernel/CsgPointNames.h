// How csgTetrahedra (CsgTetrahedra.h) names the points of its surface, so
// that every tetrahedron meeting a point makes the same one: by the simplex
// of the grid's tetrahedra it lies in (a grid node, edge, face or
// tetrahedron: its lowest node and the corners of the voxel there that it
// spans) and the functions that are zero at it (up to three, or the piece
// whose centre it is). One layer of voxels keeps its points by name, each
// once (LayerOutput), with its triangles.
//
// (Internal to the meshing kernel: not installed.)
#pragma once

#include "CsgTetrahedra.h"

#include "Geometry2.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace geosketch
{
namespace csg
{
constexpr std::uint32_t None = CsgSurface::NoFunction;
constexpr std::uint64_t Pad = 0x1fffff; // an unused slot of a function code
/// Set in a function code that names the centre of a piece (a polygon
/// fanned from its centre): the piece's function at bits 24 on, its index
/// in its tetrahedron below.
constexpr std::uint64_t CentreBit = std::uint64_t(1) << 63;

/// A point's name: the simplex of the grid's tetrahedra it lies in (its
/// lowest node and which corners of the voxel there it spans) and the
/// functions that are zero at it.
struct Key
{
  std::uint64_t simplex = 0;
  std::uint64_t functions = 0;
  bool operator==(const Key& o) const { return simplex == o.simplex && functions == o.functions; }
  bool operator<(const Key& o) const { return simplex < o.simplex || (simplex == o.simplex && functions < o.functions); }
};

struct KeyHash
{
  std::size_t operator()(const Key& k) const
  {
    // (A finalizer's mixing: the tables use the low bits.)
    std::uint64_t x = k.simplex * 0x9E3779B97F4A7C15ull ^ (k.functions + 0x632BE59BD9B4E019ull);
    x ^= x >> 33;
    x *= 0xFF51AFD7ED558CCDull;
    x ^= x >> 33;
    x *= 0xC4CEB9FE1A85EC53ull;
    x ^= x >> 33;
    return static_cast<std::size_t>(x);
  }
};

/// The code of up to three functions (None: no function), the same in any
/// order: 21 bits each, ascending, Pad for None.
inline std::uint64_t functionCode(std::uint32_t a, std::uint32_t b = None, std::uint32_t c = None)
{
  std::uint64_t f[3] = { a == None ? Pad : a, b == None ? Pad : b, c == None ? Pad : c };
  std::sort(f, f + 3);
  return (f[0] << 42) | (f[1] << 21) | f[2];
}

inline bool codeHas(std::uint64_t code, std::uint32_t f)
{
  if (code & CentreBit)
    return false;
  return ((code >> 42) & Pad) == f || ((code >> 21) & Pad) == f || (code & Pad) == f;
}

inline std::array<std::uint32_t, 3> functionsOf(std::uint64_t code)
{
  if (code & CentreBit)
  {
    const std::uint64_t f = (code >> 24) & Pad;
    return { f == Pad ? None : static_cast<std::uint32_t>(f), None, None };
  }
  std::array<std::uint32_t, 3> f{};
  const std::uint64_t s[3] = { (code >> 42) & Pad, (code >> 21) & Pad, code & Pad };
  for (int i = 0; i < 3; ++i)
    f[static_cast<std::size_t>(i)] = s[i] == Pad ? None : static_cast<std::uint32_t>(s[i]);
  return f;
}

/// A point of the surface as one tetrahedron sees it: its name, place, and
/// the nodes (ascending) with the weights that give any function there.
struct Vertex
{
  Key key;
  Point3 x = Point3::Zero();
  int count = 0;
  std::array<std::size_t, 4> node{};
  std::array<double, 4> w{};
};

/// One layer's points (named, each once) and triangles.
struct LayerOutput
{
  std::vector<Key> keys;
  std::vector<Point3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint32_t> function;
  std::vector<std::uint32_t> suspects; // points where the set may pinch (touching wedges or corners)
  std::uint32_t add(const Vertex& v) { return add(v.key, v.x); }
  std::uint32_t add(const Key& key, const Point3& x)
  {
    if (2 * (keys.size() + 1) > Table.size())
      grow();
    std::size_t h = KeyHash()(key) & (Table.size() - 1);
    for (;; h = (h + 1) & (Table.size() - 1))
    {
      const std::uint32_t at = Table[h];
      if (at == Empty)
        break;
      if (keys[at] == key)
        return at;
    }
    Table[h] = static_cast<std::uint32_t>(keys.size());
    keys.push_back(key);
    points.push_back(x);
    return Table[h];
  }
  /// The point named so, or Empty.
  std::uint32_t find(const Key& key) const
  {
    if (Table.empty())
      return Empty;
    for (std::size_t h = KeyHash()(key) & (Table.size() - 1);; h = (h + 1) & (Table.size() - 1))
    {
      const std::uint32_t at = Table[h];
      if (at == Empty || keys[at] == key)
        return at;
    }
  }
  static constexpr std::uint32_t Empty = 0xffffffffu;

private:
  void grow()
  {
    Table.assign(std::max<std::size_t>(64, 2 * Table.size()), Empty);
    for (std::uint32_t i = 0; i < keys.size(); ++i)
    {
      std::size_t h = KeyHash()(keys[i]) & (Table.size() - 1);
      while (Table[h] != Empty)
        h = (h + 1) & (Table.size() - 1);
      Table[h] = i;
    }
  }
  std::vector<std::uint32_t> Table;
};
}
}
