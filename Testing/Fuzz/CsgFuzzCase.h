// One case of FuzzCsgTetrahedra, built from the fuzzer's bytes (FuzzBytes.h):
// a small grid (2 to 8 points along each axis, spacings from 1e-3 to 1e3,
// up to 1e4 times its size from the origin), one to five functions sampled on it, and the
// cells of the partition they make (every sign pattern one clause) shared
// out among one to four sets; csgTetrahedra (CsgTetrahedra.h) on each set.
//
// The functions: planes, quadrics, noise, waves, near copies of another
// (a layer as thin as 1e-9 of its range), and constants (-1, 0 or 1: a
// value of exactly 0 counts as positive), scaled by 1e-300 to 1e6, given
// as plain arrays or as scale * (values - shift) with or without their
// spread, over the grid itself or a larger array (CsgLayout). Every
// function but a constant carries a perturbation of its own (1e-8 to 1e-3
// of its range, different at every node) that keeps the functions in
// general position, as CsgTetrahedra.h asks: no two zero sets along one face
// of the grid's tetrahedra. (Rock solids tilt their functions for the same
// reason, by 1e-8 of their range.) A set's clauses are its cells, with pairs of cells that differ
// in one function sometimes merged into one clause without it (replacing
// them or overlapping them), literals and clauses in any order.
//
// What must hold: each set's surface is closed, oriented and 2-manifold
// (MeshChecks.h) and lies in the grid's box; the sets' volumes add up to
// the box's to 1e-9; the union of every cell is the whole box, bounded by
// caps only; on four threads and through the general path only (when the
// case asks) the surface is the same, point for point. A case may instead
// ask for bad input (a value that is not finite, a function without values,
// a layout whose rows overlap): then csgTetrahedra must throw
// std::invalid_argument.
//
// csgFuzzCase returns "" when all holds, or what failed; given a stream, it
// also writes the case there in full (every value, every clause, the
// surfaces), to look into a failure.
#pragma once

#include "CsgTetrahedra.h"
#include "FuzzBytes.h"
#include "MeshChecks.h"
#include "ThreadedFor.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace geosketch::fuzz
{
namespace csgcase
{
inline std::string sameSurfaceProblem(const CsgSurface& a, const CsgSurface& b)
{
  if (a.mesh.points.size() != b.mesh.points.size() || a.mesh.triangles.size() != b.mesh.triangles.size())
    return "a different number of points or triangles";
  for (std::size_t i = 0; i < a.mesh.points.size(); ++i)
    if (a.mesh.points[i] != b.mesh.points[i] || a.pointFunctions[i] != b.pointFunctions[i])
      return "point " + std::to_string(i) + " differs";
  for (std::size_t i = 0; i < a.mesh.triangles.size(); ++i)
    if (a.mesh.triangles[i] != b.mesh.triangles[i] || a.function[i] != b.function[i])
      return "triangle " + std::to_string(i) + " differs";
  return {};
}

enum class BadInput
{
  None,
  NotFinite,
  NoValues,
  OverlappingRows
};
}

inline std::string csgFuzzCase(const std::uint8_t* data, std::size_t size, std::ostream* log = nullptr)
{
  using namespace csgcase;
  FuzzBytes in(data, size); // (read in statements of their own: the order of a call's arguments is the compiler's)

  // The grid, and the (possibly larger) array its functions are sampled on.
  GridGeometry grid;
  grid.nx = in.range(2, 8), grid.ny = in.range(2, 8), grid.nz = in.range(2, 8);
  for (int a = 0; a < 3; ++a)
  {
    const double step = in.pick({ 1.0, 0.5, 2.0, 0.1, 10.0, 1e-3, 1e3, 0.37 });
    grid.spacing(a) = step * (1.0 + 0.25 * in.unit());
    // Up to 1e4 times the box's size from the origin (a box of 100 m in
    // UTM coordinates): beyond, the points' own rounding shows in 1e-9 of
    // the volume.
    const int n = a == 0 ? grid.nx : a == 1 ? grid.ny : grid.nz;
    grid.origin(a) = in.pick({ 0.0, 1.0, -0.5, 37.0, -300.0, 1e4 }) * grid.spacing(a) * (n - 1);
  }
  int before[3] = { 0, 0, 0 }, after[3] = { 0, 0, 0 };
  const bool padded = in.flag();
  if (padded)
    for (int a = 0; a < 3; ++a)
      before[a] = in.range(0, 2), after[a] = in.range(0, 2);
  GridGeometry sampled = grid;
  sampled.nx += before[0] + after[0], sampled.ny += before[1] + after[1], sampled.nz += before[2] + after[2];
  for (int a = 0; a < 3; ++a)
    sampled.origin(a) -= before[a] * grid.spacing(a);
  CsgLayout layout;
  if (padded)
  {
    layout.origin = static_cast<std::size_t>(before[0] + sampled.nx * (before[1] + sampled.ny * before[2]));
    layout.rowStride = static_cast<std::size_t>(sampled.nx);
    layout.layerStride = static_cast<std::size_t>(sampled.nx) * static_cast<std::size_t>(sampled.ny);
  }
  const Point3 lo = grid.origin, extent(grid.spacing.x() * (grid.nx - 1), grid.spacing.y() * (grid.ny - 1),
                                   grid.spacing.z() * (grid.nz - 1));
  const Point3 hi = lo + extent, centre = lo + 0.5 * extent;
  const double boxVolume = extent.prod();

  // The functions, on the sampled array; node positions in the unit cube of
  // the grid's box.
  const int partition = in.range(1, 5);
  const int unused = in.range(0, 1);
  const int functions = partition + unused;
  const std::size_t n = sampled.size();
  std::vector<std::vector<double>> base; // each function as made, before its magnitude and representation
  std::vector<std::vector<double>> samples;
  std::vector<CsgFunction> values;
  auto unitPosition = [&](std::size_t node)
  {
    const int i = static_cast<int>(node % static_cast<std::size_t>(sampled.nx));
    const int j = static_cast<int>(node / static_cast<std::size_t>(sampled.nx) % static_cast<std::size_t>(sampled.ny));
    const int k = static_cast<int>(node / (static_cast<std::size_t>(sampled.nx) * static_cast<std::size_t>(sampled.ny)));
    return Point3(static_cast<double>(i - before[0]) / (grid.nx - 1), static_cast<double>(j - before[1]) / (grid.ny - 1),
      static_cast<double>(k - before[2]) / (grid.nz - 1));
  };
  auto range = [](const std::vector<double>& v)
  {
    const auto [low, high] = std::minmax_element(v.begin(), v.end());
    return *high - *low;
  };
  std::ostringstream what; // the case, for the report of a failure
  what << "grid " << grid.nx << "x" << grid.ny << "x" << grid.nz << " spacing " << grid.spacing.transpose() << " origin "
       << grid.origin.transpose() << (padded ? " (in a larger array)" : "") << ";";
  for (int f = 0; f < functions; ++f)
  {
    std::vector<double> v(n);
    const int kind = in.range(0, 5);
    Random random(in.seed());
    bool perturbed = true;
    Eigen::Vector3d normal;
    for (int a = 0; a < 3; ++a)
      normal(a) = in.signedUnit();
    if (normal.squaredNorm() < 1e-6)
      normal = Eigen::Vector3d::UnitX();
    Point3 c;
    for (int a = 0; a < 3; ++a)
      c(a) = 1.4 * in.unit() - 0.2;
    const char* names[] = { "plane", "quadric", "noise", "wave", "near copy", "constant" };
    what << " f" << f << " " << names[kind];
    switch (kind)
    {
      case 0:
        for (std::size_t p = 0; p < n; ++p)
          v[p] = normal.dot(unitPosition(p) - c);
        break;
      case 1:
      {
        const double curvature = 3.0 * in.signedUnit();
        for (std::size_t p = 0; p < n; ++p)
          v[p] = normal.dot(unitPosition(p) - c) + curvature * (unitPosition(p) - c).squaredNorm();
        break;
      }
      case 2:
      {
        const double bias = in.signedUnit();
        for (std::size_t p = 0; p < n; ++p)
          v[p] = bias + random.signedUnit();
        break;
      }
      case 3:
      {
        const Eigen::Vector3d frequency = 3.0 * normal;
        const double phase = 6.3 * in.unit(), level = in.signedUnit();
        for (std::size_t p = 0; p < n; ++p)
          v[p] = std::sin(2 * M_PI * frequency.dot(unitPosition(p)) + phase) - level;
        break;
      }
      case 4:
      {
        if (f == 0)
        {
          for (std::size_t p = 0; p < n; ++p)
            v[p] = normal.dot(unitPosition(p) - c);
          break;
        }
        const std::vector<double>& g = base[static_cast<std::size_t>(in.range(0, f - 1))];
        const double sign = in.flag() ? -1.0 : 1.0;
        const double share = in.pick({ 1e-9, 1e-6, 1e-3, 0.05, 0.3 });
        const double offset = share * range(g) * (in.flag() ? -1.0 : 1.0);
        for (std::size_t p = 0; p < n; ++p)
          v[p] = sign * g[p] + offset;
        what << " (" << offset << ")";
        break;
      }
      default:
        std::fill(v.begin(), v.end(), in.pick({ -1.0, 0.0, 1.0 }));
        perturbed = in.flag();
        break;
    }
    // (Perturbations of a constant: noise 1e-8 to 1e-3 across.) Each
    // function's own, whatever the bytes: two functions made alike still
    // differ at every node (their zero sets cross at a small angle, as rock
    // solids tilt theirs by 1e-8 of their range).
    const double spread = std::max(range(v), 1.0);
    if (perturbed)
    {
      Random own(random.next() + 0x632be59bd9b4e019ull * static_cast<std::uint64_t>(f + 1));
      const double jitter = in.pick({ 1e-8, 1e-6, 1e-4, 1e-3 }) * spread;
      for (double& x : v)
        x += jitter * own.signedUnit();
      what << " jitter " << jitter;
    }
    base.push_back(v);
    const double magnitude = in.pick({ 1.0, 1e-6, 1e6, 1e-300, 1e3 });
    for (double& x : v)
      x *= magnitude;
    what << " x" << magnitude;
    // As given to csgTetrahedra: the values themselves, or values' with
    // values = scale * (values' - shift).
    CsgFunction fn;
    if (in.flag())
    {
      fn.scale = in.pick({ 1.0, -1.0, 2.5, -0.3, 1e3, 1e-3 });
      fn.shift = magnitude * in.signedUnit();
      for (double& x : v)
        x = x / fn.scale + fn.shift;
      what << " as " << fn.scale << " * (v - " << fn.shift << ")";
    }
    switch (in.range(0, 2))
    {
      case 1:
        fn.spread = range(v); // exactly, over the larger array
        break;
      case 2:
        fn.spread = 2 * range(v);
        break;
      default:
        break; // measured
    }
    what << ";";
    samples.push_back(std::move(v));
    values.push_back(fn);
  }
  for (std::size_t f = 0; f < values.size(); ++f)
    values[f].values = samples[f].data();
  // The unused function, when there is one, is the last; the partition's
  // functions are numbered in an order of the bytes'.
  std::vector<std::uint32_t> order(static_cast<std::size_t>(partition));
  for (int f = 0; f < partition; ++f)
    order[static_cast<std::size_t>(f)] = static_cast<std::uint32_t>(f);
  for (int f = partition - 1; f > 0; --f)
    std::swap(order[static_cast<std::size_t>(f)], order[static_cast<std::size_t>(in.range(0, f))]);

  // The sets: cells shared out, some pairs merged.
  const int sets = in.range(1, 4);
  const int cells = 1 << partition;
  std::vector<std::vector<int>> cellsOf(static_cast<std::size_t>(sets));
  for (int cell = 0; cell < cells; ++cell)
    cellsOf[static_cast<std::size_t>(in.range(0, sets - 1))].push_back(cell);
  auto clauseOf = [&](int cell, int dropped)
  {
    CsgClause clause;
    for (int f = 0; f < partition; ++f)
      if (f != dropped)
        clause.push_back({ order[static_cast<std::size_t>(f)], ((cell >> f) & 1) != 0 });
    return clause;
  };
  std::vector<std::vector<CsgClause>> clausesOf(static_cast<std::size_t>(sets));
  std::vector<CsgClause> everything;
  for (int s = 0; s < sets; ++s)
  {
    auto& mine = cellsOf[static_cast<std::size_t>(s)];
    auto& clauses = clausesOf[static_cast<std::size_t>(s)];
    std::vector<bool> taken(mine.size(), false);
    for (std::size_t a = 0; a < mine.size(); ++a)
    {
      if (taken[a])
        continue;
      // A cell that differs from this one in one function, in this set.
      const int f = in.range(0, partition - 1);
      const int other = mine[a] ^ (1 << f);
      const auto it = std::find(mine.begin(), mine.end(), other);
      const int how = in.range(0, 3);
      if (it != mine.end() && !taken[static_cast<std::size_t>(it - mine.begin())] && how > 0)
      {
        clauses.push_back(clauseOf(mine[a], f));
        if (how == 2) // the merged clause and both cells: overlapping clauses
        {
          clauses.push_back(clauseOf(mine[a], -1));
          clauses.push_back(clauseOf(other, -1));
        }
        taken[static_cast<std::size_t>(it - mine.begin())] = true;
      }
      else
        clauses.push_back(clauseOf(mine[a], -1));
      taken[a] = true;
    }
    for (auto& clause : clauses)
      for (std::size_t l = clause.size(); l > 1; --l)
        std::swap(clause[l - 1], clause[static_cast<std::size_t>(in.range(0, static_cast<int>(l) - 1))]);
    for (std::size_t c = clauses.size(); c > 1; --c)
      std::swap(clauses[c - 1], clauses[static_cast<std::size_t>(in.range(0, static_cast<int>(c) - 1))]);
    everything.insert(everything.end(), clauses.begin(), clauses.end());
    what << " set " << s << ": " << clauses.size() << " clauses;";
  }
  const bool threads = in.flag(), general = in.flag();
  if (log)
  {
    *log << what.str() << "\n";
    log->precision(17);
    for (std::size_t f = 0; f < values.size(); ++f)
    {
      *log << "function " << f << ": scale " << values[f].scale << " shift " << values[f].shift << " spread "
           << values[f].spread << "; values (x fastest, over the sampled array " << sampled.nx << "x" << sampled.ny << "x"
           << sampled.nz << "):";
      for (double v : samples[f])
        *log << " " << v;
      *log << "\n";
    }
    for (int s = 0; s < sets; ++s)
    {
      *log << "set " << s << ":";
      for (const CsgClause& clause : clausesOf[static_cast<std::size_t>(s)])
      {
        *log << " (";
        for (const CsgLiteral& l : clause)
          *log << (l.negated ? " -f" : " f") << l.function;
        *log << " )";
      }
      *log << "\n";
    }
  }

  // Bad input, sometimes: it must be refused.
  const int badByte = in.byte();
  const BadInput bad = badByte == 1 ? BadInput::NotFinite
    : badByte == 2                  ? BadInput::NoValues
    : badByte == 3 && padded        ? BadInput::OverlappingRows
                                    : BadInput::None;
  if (bad != BadInput::None)
  {
    std::vector<CsgFunction> broken = values;
    std::vector<CsgClause> clauses = everything;
    CsgLayout overlapping = layout;
    if (bad == BadInput::NotFinite)
    {
      const double pick = in.pick({ std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity() });
      // At a node of the grid (inside the layout), of a function a clause uses.
      const std::size_t node = layout.origin +
        static_cast<std::size_t>(in.range(0, grid.nx - 1)) +
        (layout.rowStride ? layout.rowStride : static_cast<std::size_t>(grid.nx)) * static_cast<std::size_t>(in.range(0, grid.ny - 1)) +
        (layout.layerStride ? layout.layerStride : static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny)) *
          static_cast<std::size_t>(in.range(0, grid.nz - 1));
      const std::uint32_t f = order[static_cast<std::size_t>(in.range(0, partition - 1))];
      samples[f][node] = pick;
      broken[f].spread = -1; // (a known spread says the values are finite)
      // (Only the functions of the clauses are read: merged cells may leave
      // none, or an empty clause, the whole box.)
      clauses.push_back({ { f, in.flag() } });
    }
    else if (bad == BadInput::NoValues)
    {
      if (in.flag())
        clauses.push_back({ { static_cast<std::uint32_t>(functions + in.range(0, 3)), false } });
      else
      {
        broken[order[0]].values = nullptr;
        clauses.push_back({ { order[0], in.flag() } });
      }
    }
    else
      overlapping.rowStride = static_cast<std::size_t>(grid.nx - 1);
    try
    {
      csgTetrahedra(grid, broken, clauses, sequentialFor, CsgPath::Fastest, overlapping);
    }
    catch (const std::invalid_argument&)
    {
      return {};
    }
    return "bad input (" + std::to_string(static_cast<int>(bad)) + ") was not refused: " + what.str();
  }

  double total = 0;
  std::ostringstream volumes;
  for (int s = 0; s < sets; ++s)
  {
    const auto& clauses = clausesOf[static_cast<std::size_t>(s)];
    const CsgSurface surface = csgTetrahedra(grid, values, clauses, sequentialFor, CsgPath::Fastest, layout);
    const std::string set = "set " + std::to_string(s) + " of " + what.str();
    if (log)
    {
      *log << "surface of set " << s << ": " << surface.mesh.points.size() << " points, " << surface.mesh.triangles.size()
           << " triangles\n";
      for (std::size_t i = 0; i < surface.mesh.points.size(); ++i)
        *log << "  p" << i << " " << surface.mesh.points[i].transpose() << " on " << static_cast<int>(surface.pointFunctions[i][0])
             << " " << static_cast<int>(surface.pointFunctions[i][1]) << " " << static_cast<int>(surface.pointFunctions[i][2]) << "\n";
      for (std::size_t t = 0; t < surface.mesh.triangles.size(); ++t)
        *log << "  t" << t << " " << surface.mesh.triangles[t][0] << " " << surface.mesh.triangles[t][1] << " "
             << surface.mesh.triangles[t][2] << " on " << static_cast<int>(surface.function[t]) << "\n";
    }
    if (surface.pointFunctions.size() != surface.mesh.points.size() || surface.function.size() != surface.mesh.triangles.size())
      return "the functions of the points or triangles do not match them: " + set;
    if (std::string problem = closedSurfaceProblem(surface.mesh); !problem.empty())
      return problem + ": " + set;
    if (std::string problem = outsideProblem(surface.mesh, lo, hi, 1e-9 * extent.norm()); !problem.empty())
      return problem + ": " + set;
    const double v = volumeAbout(surface.mesh, centre);
    volumes << " " << v;
    if (v < -1e-9 * boxVolume)
      return "a negative volume " + std::to_string(v) + ": " + set;
    total += v;
    if (threads)
      if (std::string problem = sameSurfaceProblem(
            surface, csgTetrahedra(grid, values, clauses, geosketch::testing::threadedFor, CsgPath::Fastest, layout));
          !problem.empty())
        return "on four threads " + problem + ": " + set;
    if (general)
      if (std::string problem =
            sameSurfaceProblem(surface, csgTetrahedra(grid, values, clauses, sequentialFor, CsgPath::GeneralOnly, layout));
          !problem.empty())
        return "through the general path " + problem + ": " + set;
  }
  if (!(std::abs(total - boxVolume) <= 1e-9 * boxVolume))
  {
    std::ostringstream s;
    s.precision(17);
    s << "the sets' volumes" << volumes.str() << " add up to " << total << ", the box's is " << boxVolume << ": " << what.str();
    return s.str();
  }
  const CsgSurface whole = csgTetrahedra(grid, values, everything, sequentialFor, CsgPath::Fastest, layout);
  if (std::string problem = closedSurfaceProblem(whole.mesh); !problem.empty())
    return problem + ": the union of all sets of " + what.str();
  for (std::uint32_t f : whole.function)
    if (f != CsgSurface::NoFunction)
      return "the union of all sets has a face on function " + std::to_string(f) + ": " + what.str();
  const double v = volumeAbout(whole.mesh, centre);
  if (!(std::abs(v - boxVolume) <= 1e-9 * boxVolume))
    return "the union of all sets has volume " + std::to_string(v) + ", not the box's " + std::to_string(boxVolume) + ": " +
      what.str();
  return {};
}
}
