// vtkClipRocksWithPlane where the plane passes through the rocks' points,
// along their edges and along their faces: the Fig. 14 solids (the map
// pipeline, 60 x 60 x 24) cut by the vertical plane through (500, 500) with
// normal (-1, -0.6, 0) (it passes through the box faces' nodes where
// x + 0.6 y = 800), by planes of grid nodes across x, y and z and along the
// grid's diagonals (along the caps' edges and the faces of the grid's
// tetrahedra, where the contacts' points and edges lie), by the box's own
// faces, and through a point, along an edge and along a face of a contact
// surface. For every plane:
// - no warning (vtkCommand::WarningEvent): every rock capped by its own
//   triangulated section, none by the fallback;
// - every rock closed, oriented and 2-manifold, with no two points in one
//   place and nothing on the removed side;
// - the caps lie in the plane and face its normal, and together cover the
//   plane's section of the box (the rocks fill it);
// - each rock's volume is its part on the kept side (computed from the
//   uncut rock, its triangles clipped one by one), and they add up to the
//   kept part of the box.
#include "MapPipeline.h"
#include "TestArguments.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkClipRocksWithPlane.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using Vec = std::array<double, 3>;

Vec sub(const Vec& a, const Vec& b) { return { a[0] - b[0], a[1] - b[1], a[2] - b[2] }; }
Vec cross(const Vec& a, const Vec& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

struct Mesh
{
  std::vector<Vec> points;
  std::vector<std::array<vtkIdType, 3>> triangles; // (polygons fanned)
  std::vector<bool> cap;                           // per triangle: from a cell with `section` 1
};

Mesh meshOf(vtkPolyData* surface)
{
  Mesh m;
  for (vtkIdType p = 0; p < surface->GetNumberOfPoints(); ++p)
  {
    Vec x;
    surface->GetPoint(p, x.data());
    m.points.push_back(x);
  }
  vtkDataArray* section = surface->GetCellData()->GetArray("section");
  const vtkIdType* ids;
  vtkIdType count;
  vtkCellArray* polys = surface->GetPolys();
  vtkIdType cell = 0;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids); ++cell)
    for (vtkIdType k = 1; k + 1 < count; ++k)
    {
      m.triangles.push_back({ ids[0], ids[k], ids[k + 1] });
      m.cap.push_back(section && section->GetTuple1(cell) != 0);
    }
  return m;
}

double enclosed(const Mesh& m)
{
  double v = 0;
  for (const auto& t : m.triangles)
    v += dot(m.points[static_cast<std::size_t>(t[0])], cross(m.points[static_cast<std::size_t>(t[1])], m.points[static_cast<std::size_t>(t[2])])) / 6;
  return v;
}

/// The volume of a closed surface's part where n . (x - origin) <= 0 (n
/// of length 1), without caps: each triangle clipped to that side, its
/// cone from the origin (whose cones over the plane have no volume).
double keptVolume(const Mesh& m, const Vec& origin, const Vec& n)
{
  double v = 0;
  for (const auto& t : m.triangles)
  {
    std::vector<Vec> polygon;
    for (int i = 0; i < 3; ++i)
    {
      const Vec a = sub(m.points[static_cast<std::size_t>(t[static_cast<std::size_t>(i)])], origin),
                b = sub(m.points[static_cast<std::size_t>(t[static_cast<std::size_t>((i + 1) % 3)])], origin);
      const double da = dot(n, a), db = dot(n, b);
      if (da <= 0)
        polygon.push_back(a);
      if ((da < 0 && db > 0) || (da > 0 && db < 0))
      {
        const double s = da / (da - db);
        polygon.push_back({ a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2]) });
      }
    }
    for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
      v += dot(polygon[0], cross(polygon[i], polygon[i + 1])) / 6;
  }
  return v;
}

/// The box as a closed surface of 12 triangles facing out.
Mesh boxMesh(const double b[6])
{
  Mesh m;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        m.points.push_back({ b[i], b[2 + j], b[4 + k] });
  const int quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  for (const auto& q : quads)
  {
    m.triangles.push_back({ q[0], q[1], q[2] });
    m.triangles.push_back({ q[0], q[2], q[3] });
  }
  return m;
}

/// The area of the plane's section of the box: the polygon of the box's
/// corners on the plane and its edges' crossings, around its centre.
double sectionArea(const double b[6], const Vec& origin, const Vec& n, double onPlane)
{
  const Mesh box = boxMesh(b);
  std::vector<Vec> at;
  auto add = [&](const Vec& p)
  {
    for (const Vec& q : at)
      if (std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) < onPlane)
        return;
    at.push_back(p);
  };
  for (int i = 0; i < 8; ++i)
    for (int j = i + 1; j < 8; ++j)
    {
      if (__builtin_popcount(i ^ j) != 1)
        continue; // (an edge: corners differing along one axis)
      const Vec a = box.points[static_cast<std::size_t>(i)], c = box.points[static_cast<std::size_t>(j)];
      const double da = dot(n, sub(a, origin)), dc = dot(n, sub(c, origin));
      if (std::abs(da) <= onPlane)
        add(a);
      if (std::abs(dc) <= onPlane)
        add(c);
      if ((da < -onPlane && dc > onPlane) || (da > onPlane && dc < -onPlane))
      {
        const double s = da / (da - dc);
        add({ a[0] + s * (c[0] - a[0]), a[1] + s * (c[1] - a[1]), a[2] + s * (c[2] - a[2]) });
      }
    }
  if (at.size() < 3)
    return 0;
  double u[3], v[3], w[3] = { n[0], n[1], n[2] };
  vtkMath::Perpendiculars(w, u, v, 0);
  Vec centre{ 0, 0, 0 };
  for (const Vec& p : at)
    for (int c = 0; c < 3; ++c)
      centre[static_cast<std::size_t>(c)] += p[static_cast<std::size_t>(c)] / static_cast<double>(at.size());
  std::sort(at.begin(), at.end(),
    [&](const Vec& p, const Vec& q)
    {
      const Vec dp = sub(p, centre), dq = sub(q, centre);
      return std::atan2(dot(dp, { v[0], v[1], v[2] }), dot(dp, { u[0], u[1], u[2] })) <
        std::atan2(dot(dq, { v[0], v[1], v[2] }), dot(dq, { u[0], u[1], u[2] }));
    });
  double area = 0;
  for (std::size_t k = 0; k < at.size(); ++k)
  {
    const Vec c = cross(sub(at[k], centre), sub(at[(k + 1) % at.size()], centre));
    area += 0.5 * std::sqrt(dot(c, c));
  }
  return area;
}

/// What is wrong with a cut rock as a closed surface (empty: nothing):
/// every directed edge once and its reverse once, one fan of triangles
/// around every point, no triangle repeating a point, no two points in
/// one place but the copies of a point of the plane where the part kept
/// touches itself (fans with no neighbour in common).
std::string closedManifold(const Mesh& m, const Vec& origin, const Vec& n, double onPlane)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> directed;
  for (const auto& t : m.triangles)
  {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      return "a triangle repeats a point";
    for (std::size_t e = 0; e < 3; ++e)
      ++directed[{ t[e], t[(e + 1) % 3] }];
  }
  for (const auto& [edge, count] : directed)
  {
    if (count != 1)
      return "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " twice in one direction";
    if (!directed.count({ edge.second, edge.first }))
      return "open edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second);
  }
  std::map<vtkIdType, std::map<vtkIdType, vtkIdType>> around;
  for (const auto& t : m.triangles)
    for (std::size_t k = 0; k < 3; ++k)
      around[t[k]][t[(k + 1) % 3]] = t[(k + 2) % 3];
  for (const auto& [point, fan] : around)
  {
    std::size_t steps = 0;
    vtkIdType at = fan.begin()->first;
    do
    {
      at = fan.at(at);
      ++steps;
    } while (at != fan.begin()->first && steps <= fan.size());
    if (steps != fan.size())
      return "the triangles around point " + std::to_string(point) + " make more than one fan";
  }
  std::map<Vec, std::vector<vtkIdType>> places;
  for (std::size_t p = 0; p < m.points.size(); ++p)
    places[m.points[p]].push_back(static_cast<vtkIdType>(p));
  for (const auto& [x, there] : places)
  {
    if (there.size() < 2)
      continue;
    std::set<vtkIdType> neighbours;
    std::size_t count = 0;
    for (vtkIdType p : there)
      for (const auto& [next, after] : around[p])
      {
        neighbours.insert(next);
        ++count;
      }
    if (neighbours.size() != count || std::abs(dot(n, sub(x, origin))) > onPlane)
    {
      std::ostringstream s;
      s << "two points at " << x[0] << " " << x[1] << " " << x[2];
      return s.str();
    }
  }
  return "";
}

struct Cut
{
  std::string name;
  Vec origin, normal;
};
}

int TestClipRocksThroughGridNodes(int argc, char* argv[])
{
  const TestArguments args(argc, argv);
  MapPipeline pipeline(args.data + "/maps/fig14-complex.json", 60, 60, 24);
  pipeline.solids->Update();
  vtkMultiBlockDataSet* solids = pipeline.solids->GetOutput();
  vtkImageData* grid = pipeline.model->GetOutput();
  double bounds[6];
  grid->GetBounds(bounds);
  const double* o = grid->GetOrigin();
  const double* h = grid->GetSpacing();
  auto node = [&](int i, int j, int k) { return Vec{ o[0] + i * h[0], o[1] + j * h[1], o[2] + k * h[2] }; };
  const double size = std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] });
  const double boxVolume = (bounds[1] - bounds[0]) * (bounds[3] - bounds[2]) * (bounds[5] - bounds[4]);

  std::vector<Mesh> rocks;
  for (unsigned int b = 0; b < solids->GetNumberOfBlocks(); ++b)
    rocks.push_back(meshOf(vtkPolyData::SafeDownCast(solids->GetBlock(b))));
  int failures = 0;
  auto fail = [&](const std::string& what)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++failures;
  };
  if (rocks.size() != 8)
    fail("Fig. 14 has " + std::to_string(rocks.size()) + " rocks, not 8");
  double filled = 0;
  for (const Mesh& r : rocks)
    filled += enclosed(r);
  if (std::abs(filled - boxVolume) > 1e-9 * boxVolume)
    fail("the rocks fill " + std::to_string(filled) + " of the box's " + std::to_string(boxVolume));

  // A triangle of a contact (Dolomite's, none of its points on the box's
  // faces), the largest: a plane through its point, along its edge, along it.
  const Mesh& dolomite = rocks.front();
  std::array<vtkIdType, 3> contact{ -1, -1, -1 };
  double largest = 0;
  for (const auto& t : dolomite.triangles)
  {
    bool inside = true;
    for (vtkIdType p : t)
      for (int a = 0; a < 3; ++a)
      {
        const double x = dolomite.points[static_cast<std::size_t>(p)][static_cast<std::size_t>(a)];
        inside = inside && x > bounds[2 * a] + 1e-6 * size && x < bounds[2 * a + 1] - 1e-6 * size;
      }
    const Vec c = cross(sub(dolomite.points[static_cast<std::size_t>(t[1])], dolomite.points[static_cast<std::size_t>(t[0])]),
      sub(dolomite.points[static_cast<std::size_t>(t[2])], dolomite.points[static_cast<std::size_t>(t[0])]));
    if (inside && dot(c, c) > largest)
      largest = dot(c, c), contact = t;
  }
  if (contact[0] < 0)
    fail("Dolomite has no triangle inside the box");
  const Vec c0 = dolomite.points[static_cast<std::size_t>(std::max<vtkIdType>(contact[0], 0))],
            c1 = dolomite.points[static_cast<std::size_t>(std::max<vtkIdType>(contact[1], 0))],
            c2 = dolomite.points[static_cast<std::size_t>(std::max<vtkIdType>(contact[2], 0))];
  const Vec faceNormal = cross(sub(c1, c0), sub(c2, c0));
  const Vec edgeNormal = cross(sub(c1, c0), Vec{ 0.2, 0.7, -0.4 });

  const std::vector<Cut> cuts = {
    { "through (500, 500, -200), normal (-1, -0.6, 0)", { 500, 500, -200 }, { -1, -0.6, 0 } },
    { "the nodes' plane x = x30, east removed", node(30, 0, 0), { 1, 0, 0 } },
    { "the nodes' plane x = x30, west removed", node(30, 0, 0), { -1, 0, 0 } },
    { "the nodes' plane y = y17, north removed", node(0, 17, 0), { 0, 1, 0 } },
    { "the nodes' plane z = z12, the top removed", node(0, 0, 12), { 0, 0, 1 } },
    { "the nodes' diagonal plane x - y = x20 - y31", node(20, 31, 0), { 1, -1, 0 } },
    { "the nodes' diagonal plane x - z through (x40, z5)", node(40, 0, 5), { h[2], 0, -h[0] } },
    { "along the box's west face, nothing removed", node(0, 0, 0), { -1, 0, 0 } },
    { "along the box's top, nothing removed", node(0, 0, 23), { 0, 0, 1 } },
    { "along the box's north face, nothing removed", node(0, 59, 0), { 0, 1, 0 } },
    { "along the box's west face, everything removed", node(0, 0, 0), { 1, 0, 0 } },
    { "through a point of a contact", c0, { 0.3, -0.5, 0.81 } },
    { "along an edge of a contact", c0, edgeNormal },
    { "along a face of a contact", c0, faceNormal },
    { "along a face of a contact, the other side removed", c0, { -faceNormal[0], -faceNormal[1], -faceNormal[2] } },
  };

  vtkNew<vtkClipRocksWithPlane> clip;
  clip->SetInputConnection(pipeline.solids->GetOutputPort());
  int warnings = 0;
  vtkNew<vtkCallbackCommand> onWarning;
  onWarning->SetClientData(&warnings);
  onWarning->SetCallback([](vtkObject*, unsigned long, void* count, void* text)
    {
      ++*static_cast<int*>(count);
      std::cerr << "warning: " << static_cast<const char*>(text) << "\n";
    });
  clip->AddObserver(vtkCommand::WarningEvent, onWarning);
  clip->AddObserver(vtkCommand::ErrorEvent, onWarning);

  for (const Cut& cut : cuts)
  {
    Vec n = cut.normal;
    const double length = std::sqrt(dot(n, n));
    for (double& x : n)
      x /= length;
    const int before = warnings, failuresBefore = failures;
    clip->SetOrigin(cut.origin.data());
    clip->SetNormal(cut.normal.data());
    clip->Update();
    vtkMultiBlockDataSet* out = clip->GetOutput();
    if (warnings != before)
      fail(cut.name + ": " + std::to_string(warnings - before) + " warnings");
    const double onPlane = 1e-9 * size;
    double keptSum = 0, capArea = 0;
    int capped = 0, gone = 0;
    for (unsigned int b = 0; b < out->GetNumberOfBlocks() && b < rocks.size(); ++b)
    {
      const std::string rock = cut.name + ", rock " + std::to_string(b);
      auto* piece = vtkPolyData::SafeDownCast(out->GetBlock(b));
      if (!piece)
      {
        fail(rock + ": no block");
        continue;
      }
      const Mesh m = meshOf(piece);
      const double kept = keptVolume(rocks[b], cut.origin, n), full = enclosed(rocks[b]);
      if (m.triangles.empty())
      {
        ++gone;
        if (kept > 1e-9 * boxVolume)
          fail(rock + ": gone, but " + std::to_string(kept) + " of it is on the kept side");
        continue;
      }
      if (piece->GetCellData()->GetArray("section") == nullptr || piece->GetCellData()->GetAbstractArray("rock") == nullptr)
        fail(rock + ": no cell data `section` or `rock`");
      const std::string wrong = closedManifold(m, cut.origin, n, onPlane);
      if (!wrong.empty())
        fail(rock + ": " + wrong);
      double farthest = -1e300;
      for (const Vec& p : m.points)
        farthest = std::max(farthest, dot(n, sub(p, cut.origin)));
      if (farthest > onPlane)
        fail(rock + ": a point on the removed side (" + std::to_string(farthest) + ")");
      bool hasCap = false;
      for (std::size_t t = 0; t < m.triangles.size(); ++t)
      {
        if (!m.cap[t])
          continue;
        hasCap = true;
        const Vec& a = m.points[static_cast<std::size_t>(m.triangles[t][0])];
        const Vec& p = m.points[static_cast<std::size_t>(m.triangles[t][1])];
        const Vec& q = m.points[static_cast<std::size_t>(m.triangles[t][2])];
        for (const Vec* x : { &a, &p, &q })
          if (std::abs(dot(n, sub(*x, cut.origin))) > onPlane)
          {
            fail(rock + ": a cap's point off the plane");
            break;
          }
        const Vec area = cross(sub(p, a), sub(q, a));
        if (dot(area, n) <= 0)
          fail(rock + ": a cap facing away from the normal");
        capArea += 0.5 * std::sqrt(dot(area, area));
      }
      capped += hasCap;
      const double volume = enclosed(m);
      if (std::abs(volume - kept) > 1e-9 * boxVolume)
        fail(rock + ": volume " + std::to_string(volume) + ", its part on the kept side " + std::to_string(kept));
      keptSum += volume;
    }
    const double keptBox = keptVolume(boxMesh(bounds), cut.origin, n), section = sectionArea(bounds, cut.origin, n, onPlane);
    if (std::abs(keptSum - keptBox) > 1e-9 * boxVolume)
      fail(cut.name + ": the rocks' kept volumes add up to " + std::to_string(keptSum) + ", the box's kept part is " + std::to_string(keptBox));
    // (A plane along a face of the box with the box on the removed side
    // leaves no section.)
    const double expectedCaps = keptBox > 1e-9 * boxVolume ? section : 0.0;
    if (std::abs(capArea - expectedCaps) > 1e-9 * size * size)
      fail(cut.name + ": the caps cover " + std::to_string(capArea) + ", the plane's section of the box is " + std::to_string(expectedCaps));
    std::cout << cut.name << ": " << capped << " rocks capped, " << gone << " gone, kept " << keptSum << " of " << boxVolume
              << " (the box's kept part " << keptBox << "), caps " << capArea << " (section " << section << ")"
              << (failures == failuresBefore ? "" : " FAILED") << "\n";
  }
  return failures == 0 ? 0 : 1;
}
