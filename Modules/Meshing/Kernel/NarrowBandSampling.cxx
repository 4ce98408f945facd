#include "NarrowBandSampling.h"

#include "LargeBuffer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <mutex>

namespace geosketch
{
std::vector<double> sampleNarrowBand(const ScalarFunction& f, const GridGeometry& g,
  const std::vector<double>& isoValues, const NarrowBandOptions& options, const ParallelFor& parallel,
  NarrowBandStatistics* statistics)
{
  std::vector<double> out(g.size());
  sampleNarrowBand(f, g, isoValues, options, parallel, statistics, nullptr,
    [&](std::size_t p, double v, bool) { out[p] = v; });
  return out;
}

void sampleNarrowBand(const ScalarFunction& f, const GridGeometry& g, const std::vector<double>& isoIn,
  const NarrowBandOptions& options, const ParallelFor& parallel, NarrowBandStatistics* statistics,
  const char* needed, const SampleSink& sink)
{
  const int step = std::max(1, options.step);
  const int n[3] = { g.nx, g.ny, g.nz };
  // Coarse indices along each axis: 0, step, 2 step, ..., and the last node.
  std::vector<int> coarse[3];
  for (int a = 0; a < 3; ++a)
  {
    for (int i = 0; i < n[a] - 1; i += step)
      coarse[a].push_back(i);
    coarse[a].push_back(n[a] - 1);
  }
  const std::size_t cx = coarse[0].size(), cy = coarse[1].size(), cz = coarse[2].size();
  const std::size_t cells = (cx - 1) * (cy - 1) * (cz - 1);
  const bool own = options.numbering == std::array<std::size_t, 4>{ { 0, 0, 0, 0 } };
  const std::size_t origin = own ? 0 : options.numbering[0], sx = own ? 1 : options.numbering[1];
  const std::size_t sy = own ? static_cast<std::size_t>(g.nx) : options.numbering[2];
  const std::size_t sz = own ? static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny) : options.numbering[3];
  auto fine = [&](int i, int j, int k)
  { return origin + static_cast<std::size_t>(i) * sx + static_cast<std::size_t>(j) * sy + static_cast<std::size_t>(k) * sz; };
  // The coarse cells that hold a needed node, and their corners.
  std::vector<char> active(cells, 1), corner(cx * cy * cz, needed ? 0 : 1);
  if (needed)
  {
    parallel(cells,
      [&](std::size_t b, std::size_t e)
      {
        for (std::size_t c = b; c < e; ++c)
        {
          const std::size_t ci = c % (cx - 1), cj = (c / (cx - 1)) % (cy - 1), ck = c / ((cx - 1) * (cy - 1));
          char any = 0;
          for (int k = coarse[2][ck]; k <= coarse[2][ck + 1] && !any; ++k)
            for (int j = coarse[1][cj]; j <= coarse[1][cj + 1] && !any; ++j)
            {
              const char* row = needed + fine(0, j, k);
              for (int i = coarse[0][ci]; i <= coarse[0][ci + 1]; ++i)
                any |= row[static_cast<std::size_t>(i) * sx];
            }
          active[c] = any;
        }
      });
    for (std::size_t c = 0; c < cells; ++c)
      if (active[c])
      {
        const std::size_t ci = c % (cx - 1), cj = (c / (cx - 1)) % (cy - 1), ck = c / ((cx - 1) * (cy - 1));
        for (int k = 0; k < 8; ++k)
          corner[(ci + (k & 1)) + cx * ((cj + ((k >> 1) & 1)) + cy * (ck + ((k >> 2) & 1)))] = 1;
      }
  }
  std::vector<double> cv(cx * cy * cz, std::numeric_limits<double>::quiet_NaN()), cg(cx * cy * cz, 0.0);
  std::vector<Eigen::Vector3d> cgv(options.curvature ? cx * cy * cz : 0, Eigen::Vector3d::Zero());
  std::atomic<std::size_t> evaluations{ 0 }, exact{ 0 }, interpolated{ 0 };
  parallel(cv.size(),
    [&](std::size_t b, std::size_t e)
    {
      std::size_t mine = 0;
      for (std::size_t p = b; p < e; ++p)
        if (corner[p])
        {
          const std::size_t i = p % cx, j = (p / cx) % cy, k = p / (cx * cy);
          Eigen::Vector3d grad;
          cv[p] = f(g.point(coarse[0][i], coarse[1][j], coarse[2][k]), &grad);
          cg[p] = grad.norm();
          if (options.curvature)
            cgv[p] = grad;
          ++mine;
        }
      evaluations += mine;
    });
  // The exact values found on the coarse cells' faces, for the cells on
  // the other side: two cells (four on an edge) that a surface crosses
  // refine the face between them alike and would each evaluate its nodes.
  // Over the box of the active cells, a slot per node on a coarse plane:
  // first the planes across x, then those across y (of the nodes off the x
  // planes), then across z (off both); a value's bits, or `unknown`.
  // (Atomic: the cells on both sides may be refined at once; a node both
  // evaluate gets the same value from both.)
  int lowCell[3] = { int(cx), int(cy), int(cz) }, highCell[3] = { -1, -1, -1 };
  for (std::size_t c = 0; c < cells; ++c)
    if (active[c])
    {
      const int cc[3] = { int(c % (cx - 1)), int((c / (cx - 1)) % (cy - 1)), int(c / ((cx - 1) * (cy - 1))) };
      for (int a = 0; a < 3; ++a)
        lowCell[a] = std::min(lowCell[a], cc[a]), highCell[a] = std::max(highCell[a], cc[a]);
    }
  std::vector<int> planeOf[3]; // per axis and node index: its coarse plane within the box, or -1
  int low[3] = { 0, 0, 0 }, extent[3] = { 0, 0, 0 }, planes[3] = { 0, 0, 0 };
  std::size_t planeStart[4] = { 0, 0, 0, 0 };
  if (highCell[0] >= 0)
  {
    for (int a = 0; a < 3; ++a)
    {
      planeOf[a].assign(static_cast<std::size_t>(n[a]), -1);
      for (int c = lowCell[a]; c <= highCell[a] + 1; ++c)
        planeOf[a][static_cast<std::size_t>(coarse[a][static_cast<std::size_t>(c)])] = c - lowCell[a];
      low[a] = coarse[a][static_cast<std::size_t>(lowCell[a])];
      extent[a] = coarse[a][static_cast<std::size_t>(highCell[a] + 1)] - low[a] + 1;
      planes[a] = highCell[a] + 2 - lowCell[a];
    }
    planeStart[1] = static_cast<std::size_t>(planes[0]) * extent[1] * extent[2];
    planeStart[2] = planeStart[1] + static_cast<std::size_t>(extent[0]) * planes[1] * extent[2];
    planeStart[3] = planeStart[2] + static_cast<std::size_t>(extent[0]) * extent[1] * planes[2];
  }
  constexpr std::uint64_t unknown = 0x7ff8dead0000beefull; // (a NaN no evaluation makes: at worst one is redone)
  const std::size_t faceSlots = planeStart[3];
  UninitializedLargeVector<std::atomic<std::uint64_t>> faceValues(faceSlots); // (each set below)
  parallel(faceSlots,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t q = b; q < e; ++q)
        faceValues[q].store(unknown, std::memory_order_relaxed);
    });
  auto faceSlot = [&](int i, int j, int k) -> std::ptrdiff_t
  {
    const std::size_t u = static_cast<std::size_t>(i - low[0]), v = static_cast<std::size_t>(j - low[1]),
                      w = static_cast<std::size_t>(k - low[2]);
    if (const int x = planeOf[0][static_cast<std::size_t>(i)]; x >= 0)
      return static_cast<std::ptrdiff_t>(static_cast<std::size_t>(x) + planes[0] * (v + extent[1] * w));
    if (const int y = planeOf[1][static_cast<std::size_t>(j)]; y >= 0)
      return static_cast<std::ptrdiff_t>(planeStart[1] + u + extent[0] * (static_cast<std::size_t>(y) + planes[1] * w));
    if (const int z = planeOf[2][static_cast<std::size_t>(k)]; z >= 0)
      return static_cast<std::ptrdiff_t>(planeStart[2] + u + extent[0] * (v + extent[1] * static_cast<std::size_t>(z)));
    return -1;
  };
  std::vector<double> iso = isoIn;
  std::sort(iso.begin(), iso.end());
  // (In parallel over the active cells only: a block of a faulted model
  // may hold a few neighbouring cells, which one thread would get whole.)
  std::vector<std::size_t> work;
  for (std::size_t c = 0; c < cells; ++c)
    if (active[c])
      work.push_back(c);
  parallel(work.size(),
    [&](std::size_t b, std::size_t e)
    {
      std::size_t myExact = 0, myInterpolated = 0, myOwnedExact = 0;
      std::vector<double> local;
      std::vector<char> state; // 0 unknown, 1 interpolated, 2 exact
      std::vector<std::uint32_t> wanted; // needed nodes in the box from the cell's corner (a summed-volume table)
      for (std::size_t w = b; w < e; ++w)
      {
        const std::size_t c = work[w];
        const std::size_t ci = c % (cx - 1), cj = (c / (cx - 1)) % (cy - 1), ck = c / ((cx - 1) * (cy - 1));
        const int i0 = coarse[0][ci], i1 = coarse[0][ci + 1], j0 = coarse[1][cj], j1 = coarse[1][cj + 1];
        const int k0 = coarse[2][ck], k1 = coarse[2][ck + 1];
        const int ni = i1 - i0 + 1, nj = j1 - j0 + 1, nk = k1 - k0 + 1;
        local.assign(static_cast<std::size_t>(ni) * nj * nk, 0.0);
        state.assign(local.size(), 0);
        auto at = [&](int i, int j, int k)
        { return static_cast<std::size_t>(i - i0) + ni * (static_cast<std::size_t>(j - j0) + nj * static_cast<std::size_t>(k - k0)); };
        // With `needed`: the needed nodes of the cell counted in a table
        // with a zero layer in front, so a piece of the cell without any
        // needed node is skipped (its values would be thrown away).
        const std::size_t wi = static_cast<std::size_t>(ni) + 1, wj = static_cast<std::size_t>(nj) + 1;
        auto wantedAt = [&](int i, int j, int k) -> std::uint32_t&
        {
          return wanted[static_cast<std::size_t>(i - i0 + 1) +
            wi * (static_cast<std::size_t>(j - j0 + 1) + wj * static_cast<std::size_t>(k - k0 + 1))];
        };
        // (A cell whose nodes are all needed, the most common, needs no table.)
        bool some = false; // some node of the cell not needed
        if (needed)
          for (int k = k0; k <= k1 && !some; ++k)
            for (int j = j0; j <= j1 && !some; ++j)
            {
              const std::size_t row = fine(i0, j, k);
              for (int i = 0; i < ni; ++i)
                if (!needed[row + static_cast<std::size_t>(i) * sx])
                {
                  some = true;
                  break;
                }
            }
        if (some)
        {
          wanted.assign(wi * wj * (static_cast<std::size_t>(nk) + 1), 0);
          for (int k = k0; k <= k1; ++k)
            for (int j = j0; j <= j1; ++j)
              for (int i = i0; i <= i1; ++i)
                wantedAt(i, j, k) = static_cast<std::uint32_t>((needed[fine(i, j, k)] ? 1 : 0) + wantedAt(i - 1, j, k) +
                  wantedAt(i, j - 1, k) + wantedAt(i, j, k - 1) - wantedAt(i - 1, j - 1, k) - wantedAt(i - 1, j, k - 1) -
                  wantedAt(i, j - 1, k - 1) + wantedAt(i - 1, j - 1, k - 1));
        }
        auto anyWanted = [&](int a0, int a1, int b0, int b1, int c0, int c1)
        {
          if (!some)
            return true;
          const long total = static_cast<long>(wantedAt(a1, b1, c1)) - wantedAt(a0 - 1, b1, c1) - wantedAt(a1, b0 - 1, c1) -
            wantedAt(a1, b1, c0 - 1) + wantedAt(a0 - 1, b0 - 1, c1) + wantedAt(a0 - 1, b1, c0 - 1) +
            wantedAt(a1, b0 - 1, c0 - 1) - wantedAt(a0 - 1, b0 - 1, c0 - 1);
          return total > 0;
        };
        double grad = 0;
        for (int corner = 0; corner < 8; ++corner)
        {
          const std::size_t p = (ci + (corner & 1)) + cx * ((cj + ((corner >> 1) & 1)) + cy * (ck + ((corner >> 2) & 1)));
          const std::size_t q = at(corner & 1 ? i1 : i0, (corner >> 1) & 1 ? j1 : j0, (corner >> 2) & 1 ? k1 : k0);
          local[q] = cv[p];
          state[q] = 2;
          grad = std::max(grad, cg[p]);
        }
        const double bound = options.safety * grad; // on |grad f| in the coarse cell
        // On the Hessian's norm in the coarse cell: safety times the largest
        // change of the gradient along its edges per length.
        double curvature = std::numeric_limits<double>::infinity();
        const bool outerLayer = i0 == 0 || j0 == 0 || k0 == 0 || i1 == n[0] - 1 || j1 == n[1] - 1 || k1 == n[2] - 1;
        if (options.curvature && !(options.kinkAtOuterLayer && outerLayer))
        {
          curvature = 0;
          for (int corner = 0; corner < 8; ++corner)
            for (int axis = 0; axis < 3; ++axis)
              if (!((corner >> axis) & 1))
              {
                const int other = corner | (1 << axis);
                auto id = [&](int c)
                { return (ci + (c & 1)) + cx * ((cj + ((c >> 1) & 1)) + cy * (ck + ((c >> 2) & 1))); };
                const double length = (axis == 0 ? (i1 - i0) * g.spacing.x() : axis == 1 ? (j1 - j0) * g.spacing.y() : (k1 - k0) * g.spacing.z());
                if (length > 0)
                  curvature = std::max(curvature, (cgv[id(other)] - cgv[id(corner)]).norm() / length);
              }
          curvature *= options.safety;
        }
        auto exactAt = [&](int i, int j, int k)
        {
          const std::size_t q = at(i, j, k);
          if (state[q] != 2)
          {
            const std::ptrdiff_t slot = faceSlot(i, j, k);
            const std::uint64_t bits = slot >= 0 ? faceValues[static_cast<std::size_t>(slot)].load(std::memory_order_relaxed) : unknown;
            if (bits != unknown)
              std::memcpy(&local[q], &bits, sizeof bits);
            else
            {
              local[q] = f(g.point(i, j, k), nullptr);
              ++myExact;
              if (slot >= 0)
              {
                std::uint64_t found;
                std::memcpy(&found, &local[q], sizeof found);
                faceValues[static_cast<std::size_t>(slot)].store(found, std::memory_order_relaxed);
              }
            }
            state[q] = 2;
          }
          return local[q];
        };
        // Refine the cell until each piece is either free of iso-values
        // (interpolated) or a single voxel (its corners exact).
        std::function<void(int, int, int, int, int, int)> refine = [&](int a0, int a1, int b0, int b1, int c0, int c1)
        {
          if (!anyWanted(a0, a1, b0, b1, c0, c1))
            return;
          double v[8], lo = 1e300, hi = -1e300;
          for (int corner = 0; corner < 8; ++corner)
          {
            v[corner] = exactAt(corner & 1 ? a1 : a0, (corner >> 1) & 1 ? b1 : b0, (corner >> 2) & 1 ? c1 : c0);
            lo = std::min(lo, v[corner]);
            hi = std::max(hi, v[corner]);
          }
          const double halfDiagonal =
            0.5 * Point3((a1 - a0) * g.spacing.x(), (b1 - b0) * g.spacing.y(), (c1 - c0) * g.spacing.z()).norm();
          // (The trilinear interpolant of the corners differs from f by at
          // most curvature * |cell diagonal|^2 / 8, and stays within the
          // corners' range: so does f, up to that.)
          const Point3 size((a1 - a0) * g.spacing.x(), (b1 - b0) * g.spacing.y(), (c1 - c0) * g.spacing.z());
          const double margin = std::min(bound * halfDiagonal, curvature * size.squaredNorm() / 8);
          const auto first = std::lower_bound(iso.begin(), iso.end(), lo - margin);
          if (first == iso.end() || *first > hi + margin)
          {
            // (Trilinear: along a row of x, linear between the row's ends,
            // which are bilinear in y and z.)
            const double du = a1 > a0 ? 1.0 / (a1 - a0) : 0.0;
            for (int k = c0; k <= c1; ++k)
            {
              const double t = c1 > c0 ? double(k - c0) / (c1 - c0) : 0.0;
              for (int j = b0; j <= b1; ++j)
              {
                const double w = b1 > b0 ? double(j - b0) / (b1 - b0) : 0.0;
                const double low = (1 - t) * ((1 - w) * v[0] + w * v[2]) + t * ((1 - w) * v[4] + w * v[6]);
                const double high = (1 - t) * ((1 - w) * v[1] + w * v[3]) + t * ((1 - w) * v[5] + w * v[7]);
                const std::size_t row = at(a0, j, k);
                for (int i = a0; i <= a1; ++i)
                {
                  const std::size_t q = row + static_cast<std::size_t>(i - a0);
                  if (state[q] != 0)
                    continue;
                  const double u = (i - a0) * du;
                  local[q] = (1 - u) * low + u * high;
                  state[q] = 1;
                }
              }
            }
            return;
          }
          if (a1 - a0 <= 1 && b1 - b0 <= 1 && c1 - c0 <= 1)
            return; // a voxel: its corners are exact
          const int am = a1 - a0 > 1 ? (a0 + a1) / 2 : a1, bm = b1 - b0 > 1 ? (b0 + b1) / 2 : b1;
          const int cm = c1 - c0 > 1 ? (c0 + c1) / 2 : c1;
          const int as[3] = { a0, am, a1 }, bs[3] = { b0, bm, b1 }, cs[3] = { c0, cm, c1 };
          for (int x = 0; x < 2; ++x)
            for (int y = 0; y < 2; ++y)
              for (int z = 0; z < 2; ++z)
              {
                if (as[x] == as[x + 1] && x == 1)
                  continue;
                if (bs[y] == bs[y + 1] && y == 1)
                  continue;
                if (cs[z] == cs[z + 1] && z == 1)
                  continue;
                refine(as[x], as[x + 1] > as[x] ? as[x + 1] : as[x], bs[y], bs[y + 1] > bs[y] ? bs[y + 1] : bs[y], cs[z],
                  cs[z + 1] > cs[z] ? cs[z + 1] : cs[z]);
              }
        };
        refine(i0, i1, j0, j1, k0, k1);
        // The cell's nodes, its upper faces only on the grid's side (shared
        // faces belong to the next cell).
        const int ie = ci + 2 == cx ? i1 : i1 - 1, je = cj + 2 == cy ? j1 : j1 - 1, ke = ck + 2 == cz ? k1 : k1 - 1;
        for (int k = k0; k <= ke; ++k)
          for (int j = j0; j <= je; ++j)
          {
            const std::size_t row = at(i0, j, k), fineRow = fine(i0, j, k);
            for (int i = i0; i <= ie; ++i)
            {
              const std::size_t q = row + static_cast<std::size_t>(i - i0), p = fineRow + static_cast<std::size_t>(i - i0) * sx;
              if (needed && !needed[p])
                continue;
              if (state[q] == 0) // a voxel edge's inner node cannot occur; evaluate to be safe
                exactAt(i, j, k);
              sink(p, local[q], state[q] == 2);
              myInterpolated += state[q] == 1;
              myOwnedExact += state[q] == 2;
            }
          }
      }
      evaluations += myExact;
      exact += myOwnedExact;
      interpolated += myInterpolated;
    });
  // The exact values found on the faces, handed over after all cells: a
  // cell that interpolates a node of its face gave it its interpolated
  // value, and a surface crossing an edge onto that face from the cell on
  // the other side needs it exact. (The coarse corners are every cell's
  // own, exact.)
  parallel(faceSlots,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t slot = b; slot < e; ++slot)
      {
        const std::uint64_t bits = faceValues[slot].load(std::memory_order_relaxed);
        if (bits == unknown)
          continue;
        // (The node of the slot, as faceSlot numbers them.)
        int c[3];
        if (slot < planeStart[1])
        {
          const std::size_t rest = slot / static_cast<std::size_t>(planes[0]);
          c[0] = coarse[0][static_cast<std::size_t>(lowCell[0]) + slot % static_cast<std::size_t>(planes[0])];
          c[1] = low[1] + static_cast<int>(rest % static_cast<std::size_t>(extent[1]));
          c[2] = low[2] + static_cast<int>(rest / static_cast<std::size_t>(extent[1]));
        }
        else if (slot < planeStart[2])
        {
          const std::size_t q = slot - planeStart[1], rest = q / static_cast<std::size_t>(extent[0]);
          c[0] = low[0] + static_cast<int>(q % static_cast<std::size_t>(extent[0]));
          c[1] = coarse[1][static_cast<std::size_t>(lowCell[1]) + rest % static_cast<std::size_t>(planes[1])];
          c[2] = low[2] + static_cast<int>(rest / static_cast<std::size_t>(planes[1]));
        }
        else
        {
          const std::size_t q = slot - planeStart[2], rest = q / static_cast<std::size_t>(extent[0]);
          c[0] = low[0] + static_cast<int>(q % static_cast<std::size_t>(extent[0]));
          c[1] = low[1] + static_cast<int>(rest % static_cast<std::size_t>(extent[1]));
          c[2] = coarse[2][static_cast<std::size_t>(lowCell[2]) + rest / static_cast<std::size_t>(extent[1])];
        }
        const std::size_t p = fine(c[0], c[1], c[2]);
        if (needed && !needed[p])
          continue;
        double v;
        std::memcpy(&v, &bits, sizeof v);
        sink(p, v, true);
      }
    });
  if (statistics)
  {
    statistics->evaluations = evaluations;
    statistics->exact = exact;
    statistics->interpolated = interpolated;
  }
}
}
