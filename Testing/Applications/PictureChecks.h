// Checking the pictures `geosketch render` and `geosketch view` write: the
// VTK way against a baseline (vtkTesting, with a tolerance), and by what
// must be in them. A point of the model is looked for where the scene's
// camera puts it, with the rock `geosketch query` finds there, in that
// rock's legend colour (else palette colour, RockColors.h `rockColor`) as
// the scenes light it: ambient 0.25 and diffuse 0.8 under the headlight
// (vtkGeologicBlockScene, vtkCutBlockScene), and under view's translucent
// cut plane (opacity 0.15, white) where that lies over it.
#pragma once

#include "CliRun.h"

#include "MapDocumentIO.h"
#include "RockColors.h"

#include "vtkCamera.h"
#include "vtkGeologicBlockScene.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTesting.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace geosketch::clitest
{
using Vec3 = std::array<double, 3>;

inline Vec3 operator+(const Vec3& a, const Vec3& b)
{
  return { a[0] + b[0], a[1] + b[1], a[2] + b[2] };
}
inline Vec3 operator-(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
inline Vec3 operator*(double s, const Vec3& a)
{
  return { s * a[0], s * a[1], s * a[2] };
}
inline double dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vec3 unit(const Vec3& a)
{
  return (1.0 / std::sqrt(dot(a, a))) * a;
}

/// A picture as VTK reads it: pixel (x, y) counted from the bottom left, as
/// display coordinates are; colours in [0, 1].
struct Picture
{
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  Vec3 at(int x, int y) const
  {
    const std::size_t k = 3 * (static_cast<std::size_t>(y) * width + x);
    return { rgb[k] / 255.0, rgb[k + 1] / 255.0, rgb[k + 2] / 255.0 };
  }
};

/// Where a picture is to be looked at (display position).
using Counted = std::function<bool(double, double)>;

inline Picture readPng(const std::string& path)
{
  Picture p;
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str()))
    return p;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  auto* scalars = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  if (!scalars || scalars->GetNumberOfComponents() < 3)
    return p;
  int dims[3];
  image->GetDimensions(dims);
  p.width = dims[0];
  p.height = dims[1];
  const int n = scalars->GetNumberOfComponents();
  p.rgb.resize(3 * static_cast<std::size_t>(p.width) * p.height);
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(p.width) * p.height; ++i)
    for (int c = 0; c < 3; ++c)
      p.rgb[3 * i + c] = scalars->GetValue(i * n + c);
  return p;
}

/// The picture `png` compared with `Testing/Data/Baseline/<name>.png` (or
/// `<name>_1.png`) by vtkTesting at VTK's usual threshold; on failure the
/// picture, the baseline and their difference are in the temporary folder.
inline ::testing::AssertionResult matchesBaseline(const std::string& png, const std::string& name)
{
  vtkNew<vtkTesting> testing;
  const std::string baseline = std::string(GEOSKETCH_BASELINE_DIR) + "/" + name + ".png";
  for (const std::string& a : { std::string("-V"), baseline, std::string("-T"), std::string(GEOSKETCH_TEST_TEMP) })
    testing->AddArgument(a.c_str());
  std::ostringstream log;
  const int result = testing->RegressionTest(png, 0.15, log);
  if (result == vtkTesting::PASSED)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << png << " differs from " << baseline << " (difference "
                                       << testing->GetImageDifference() << "; pictures in " << GEOSKETCH_TEST_TEMP
                                       << "):\n"
                                       << log.str();
}

/// The rocks of a map as `interpret` reports them (series by series, oldest
/// first), each with its colour: rockColor(document, name, its position).
struct Rocks
{
  std::vector<std::string> names;
  std::vector<Vec3> colors;
  std::vector<int> series, ages;
  int index(const std::string& name) const
  {
    const auto it = std::find(names.begin(), names.end(), name);
    return it == names.end() ? -1 : static_cast<int>(it - names.begin());
  }
};

inline Rocks mapRocks(const std::string& map)
{
  Rocks r;
  const Outcome report = run("interpret " + map);
  EXPECT_EQ(report.code, 0) << report.err;
  const nlohmann::json j = nlohmann::json::parse(report.out, nullptr, false);
  if (j.is_discarded() || !j.contains("rocks"))
    return r;
  const MapDocument document = readMapDocument(map);
  for (const auto& rock : j["rocks"])
  {
    const std::string name = rock["name"].get<std::string>();
    const Rgb c = rockColor(document, name, static_cast<int>(r.names.size()));
    r.names.push_back(name);
    r.colors.push_back({ c[0], c[1], c[2] });
    r.series.push_back(rock["series"].get<int>());
    r.ages.push_back(rock["age"].is_null() ? -1 : rock["age"].get<int>());
  }
  return r;
}

enum PixelClass
{
  Background = -1,
  Unknown = -2
};

/// What a pixel shows: Background (the scene's white), the index of the rock
/// whose colour c explains it best as p = k c + m (1, 1, 1) (shading k in
/// [0.15, 1.1], a white veil m in [0, veil]) within `tolerance`, else
/// Unknown (text, widgets, edges).
inline int classify(const Vec3& p, const std::vector<Vec3>& colors, double veil = 0.0, double tolerance = 0.03)
{
  if (std::min({ p[0], p[1], p[2] }) > 0.88 && std::max({ p[0], p[1], p[2] }) - std::min({ p[0], p[1], p[2] }) < 0.03)
    return Background;
  int best = Unknown;
  double bestResidual = tolerance;
  for (std::size_t r = 0; r < colors.size(); ++r)
  {
    const Vec3& c = colors[r];
    // Least squares for (k, m), then clamped: m first, k for that m.
    const double cc = dot(c, c), c1 = c[0] + c[1] + c[2], pc = dot(p, c), p1 = p[0] + p[1] + p[2];
    double m = 0;
    if (veil > 0)
    {
      const double det = cc * 3 - c1 * c1;
      m = std::abs(det) > 1e-12 ? (cc * p1 - c1 * pc) / det : 0.0;
      m = std::clamp(m, 0.0, veil);
    }
    const Vec3 q = { p[0] - m, p[1] - m, p[2] - m };
    const double k = std::clamp(dot(q, c) / cc, 0.15, 1.1);
    const Vec3 e = q - k * c;
    const double residual = std::sqrt(dot(e, e));
    if (residual < bestResidual)
    {
      bestResidual = residual;
      best = static_cast<int>(r);
    }
  }
  return best;
}

/// The colour `c` takes on a flat face of normal `normal` under the scenes'
/// light: the headlight (along the camera's direction of projection) with
/// ambient 0.25 and diffuse 0.8; `veiled` under the cut plane's white at
/// opacity 0.15.
inline Vec3 shaded(const Vec3& c, const Vec3& normal, const Vec3& towardCamera, bool veiled)
{
  const double k = 0.25 + 0.8 * std::max(0.0, dot(unit(normal), unit(towardCamera)));
  Vec3 e = { std::min(1.0, k * c[0]), std::min(1.0, k * c[1]), std::min(1.0, k * c[2]) };
  if (veiled)
    e = Vec3{ 0.15, 0.15, 0.15 } + 0.85 * e;
  return e;
}

/// What a pixel on a face shows: the index of the rock whose colour shaded
/// as on that face is nearest (within `tolerance`), Background when the
/// scene's white is, else Unknown.
inline int classifyOnFace(const Vec3& p, const std::vector<Vec3>& colors, const Vec3& normal,
  const Vec3& towardCamera, bool veiled, double tolerance = 0.03)
{
  int best = Unknown;
  double bestDistance = tolerance;
  const Vec3 white = { 1, 1, 1 };
  if (std::sqrt(dot(p - white, p - white)) < tolerance)
    return Background;
  for (std::size_t r = 0; r < colors.size(); ++r)
  {
    const Vec3 e = p - shaded(colors[r], normal, towardCamera, veiled);
    const double d = std::sqrt(dot(e, e));
    if (d < bestDistance)
    {
      bestDistance = d;
      best = static_cast<int>(r);
    }
  }
  return best;
}

/// A camera as VTK has it, and the window it draws into.
struct Camera
{
  Vec3 position{}, focalPoint{}, viewUp{};
  double viewAngle = 30;
  int width = 0, height = 0;

  /// Display coordinates (pixels from the bottom left) of a point.
  std::array<double, 2> project(const Vec3& p) const
  {
    vtkNew<vtkCamera> camera;
    camera->SetPosition(position.data());
    camera->SetFocalPoint(focalPoint.data());
    camera->SetViewUp(viewUp.data());
    camera->SetViewAngle(viewAngle);
    camera->SetClippingRange(1e-3, 1e7);
    vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(double(width) / height, -1, 1);
    const double in[4] = { p[0], p[1], p[2], 1 };
    double out[4];
    m->MultiplyPoint(in, out);
    return { (out[0] / out[3] + 1) * 0.5 * width, (out[1] / out[3] + 1) * 0.5 * height };
  }

  /// The camera of `geosketch view`'s state (its "camera" and "size").
  static Camera fromState(const nlohmann::json& state)
  {
    Camera c;
    for (int a = 0; a < 3; ++a)
    {
      c.position[a] = state["camera"]["position"][a].get<double>();
      c.focalPoint[a] = state["camera"]["focal_point"][a].get<double>();
      c.viewUp[a] = state["camera"]["view_up"][a].get<double>();
    }
    c.viewAngle = state["camera"]["view_angle"].get<double>();
    c.width = state["size"][0].get<int>();
    c.height = state["size"][1].get<int>();
    return c;
  }

  /// The camera vtkGeologicBlockScene gives view `view` of a scene of
  /// `bounds` with a legend, in a window of width x height.
  static Camera ofScene(int view, const std::array<double, 6>& bounds, int width, int height)
  {
    vtkNew<vtkGeologicBlockScene> scene;
    scene->SetView(view);
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkRenderWindow> window; // never drawn: it gives the renderer its aspect
    window->SetOffScreenRendering(1);
    window->AddRenderer(renderer);
    window->SetSize(width, height);
    scene->PlaceCamera(renderer, bounds.data());
    vtkCamera* camera = renderer->GetActiveCamera();
    Camera c;
    camera->GetPosition(c.position.data());
    camera->GetFocalPoint(c.focalPoint.data());
    camera->GetViewUp(c.viewUp.data());
    c.viewAngle = camera->GetViewAngle();
    c.width = width;
    c.height = height;
    return c;
  }
};

/// A flat piece of the model's surface: the points corner + s u + t v (s, t
/// in [0, 1]) whose outward normal is `outward`, with `keep` saying which of
/// them are part of the surface (a face cut short by a cut), `veiled` when
/// view's translucent cut plane lies on it.
struct Face
{
  std::string name;
  Vec3 corner, u, v, outward;
  std::function<bool(const Vec3&)> keep = [](const Vec3&) { return true; };
  bool veiled = false;
};

/// The six faces of the box [x0, x1] x [y0, y1] x [z0, z1].
inline std::vector<Face> boxFaces(const std::array<double, 6>& b)
{
  const double dx = b[1] - b[0], dy = b[3] - b[2], dz = b[5] - b[4];
  return {
    { "top", { b[0], b[2], b[5] }, { dx, 0, 0 }, { 0, dy, 0 }, { 0, 0, 1 } },
    { "bottom", { b[0], b[2], b[4] }, { dx, 0, 0 }, { 0, dy, 0 }, { 0, 0, -1 } },
    { "south", { b[0], b[2], b[4] }, { dx, 0, 0 }, { 0, 0, dz }, { 0, -1, 0 } },
    { "north", { b[0], b[3], b[4] }, { dx, 0, 0 }, { 0, 0, dz }, { 0, 1, 0 } },
    { "west", { b[0], b[2], b[4] }, { 0, dy, 0 }, { 0, 0, dz }, { -1, 0, 0 } },
    { "east", { b[1], b[2], b[4] }, { 0, dy, 0 }, { 0, 0, dz }, { 1, 0, 0 } },
  };
}

/// A point of the model's surface with the rock there.
struct Sample
{
  std::string face;
  Vec3 at;
  std::string rock;
};

/// Points on an n x n grid of each face (inset by half a cell), moved a
/// hair inside the model, with the rock `geosketch query` gives there; only
/// points whose eight neighbours `delta` away along the face have the same
/// rock are kept (so none lies on a contact, where the mesh may differ from
/// the model by a cell).
inline std::vector<Sample> surfaceRocks(
  const std::string& map, const std::vector<Face>& faces, int n, double delta, double inside = 0.5)
{
  std::vector<Sample> candidates;
  std::vector<std::vector<Vec3>> probes;
  for (const Face& f : faces)
  {
    const Vec3 du = delta * unit(f.u), dv = delta * unit(f.v), in = (-inside) * unit(f.outward);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
      {
        const Vec3 p = f.corner + ((i + 0.5) / n) * f.u + ((j + 0.5) / n) * f.v + in;
        if (!f.keep(p))
          continue;
        std::vector<Vec3> around;
        for (int a = -1; a <= 1; ++a)
          for (int b = -1; b <= 1; ++b)
            around.push_back(p + double(a) * du + double(b) * dv);
        candidates.push_back({ f.name, p, "" });
        probes.push_back(around);
      }
  }
  std::ostringstream points;
  points.precision(17);
  for (const auto& around : probes)
    for (const Vec3& q : around)
      points << q[0] << " " << q[1] << " " << q[2] << "\n";
  const std::string file = writeTemp("probes.txt", points.str());
  const Outcome r = run("query " + map + " --points " + file);
  EXPECT_EQ(r.code, 0) << r.err;
  std::istringstream out(r.out);
  std::vector<Sample> kept;
  for (std::size_t c = 0; c < candidates.size(); ++c)
  {
    std::set<std::string> seen;
    for (std::size_t k = 0; k < probes[c].size(); ++k)
    {
      std::string rock;
      std::getline(out, rock);
      seen.insert(rock);
    }
    if (seen.size() == 1 && *seen.begin() != "-" && *seen.begin() != "?")
      kept.push_back({ candidates[c].face, candidates[c].at, *seen.begin() });
  }
  return kept;
}

/// How far the picture agrees with the samples: for each sample whose face
/// the camera sees (and that `counted` lets through, by display position),
/// whether the pixel where the camera puts `place(sample.at)` shows its rock
/// as lit on that face (classifyOnFace). `place` maps the model's
/// coordinates to the scene's (z exaggerated by `zscale`).
struct Agreement
{
  int points = 0, agree = 0;
  std::map<std::string, std::array<int, 2>> byRock; // rock: {points, agree}
  std::map<std::string, std::array<int, 2>> byFace;
  double fraction() const { return points ? double(agree) / points : 0.0; }
  std::string summary() const
  {
    std::ostringstream s;
    s << agree << " of " << points << " points show their rock;";
    for (const auto& [rock, n] : byRock)
      s << " " << rock << " " << n[1] << "/" << n[0];
    s << "; faces:";
    for (const auto& [face, n] : byFace)
      s << " " << face << " " << n[1] << "/" << n[0];
    return s.str();
  }
};

inline Agreement agreement(const Picture& picture, const Camera& camera, const std::vector<Face>& faces,
  const std::vector<Sample>& samples, const Rocks& rocks, double zscale,
  const std::function<Vec3(const Vec3&)>& place,
  const Counted& counted = [](double, double) { return true; })
{
  Agreement a;
  std::map<std::string, const Face*> byName;
  for (const Face& f : faces)
    byName[f.name] = &f;
  const Vec3 towardCamera = camera.position - camera.focalPoint;
  for (const Sample& s : samples)
  {
    const Face& f = *byName.at(s.face);
    // A normal of the scene: z exaggerated, the normal's z shrinks.
    const Vec3 normal = unit(Vec3{ f.outward[0], f.outward[1], f.outward[2] / zscale });
    const Vec3 p = place(s.at);
    if (dot(normal, camera.position - p) <= 0)
      continue; // a face turned away from the camera
    const auto d = camera.project(p);
    const int x = static_cast<int>(std::floor(d[0])), y = static_cast<int>(std::floor(d[1]));
    if (!picture.contains(x, y) || !counted(d[0], d[1]))
      continue;
    const bool ok = classifyOnFace(picture.at(x, y), rocks.colors, normal, towardCamera, f.veiled) == rocks.index(s.rock);
    ++a.points;
    a.agree += ok;
    ++a.byRock[s.rock][0];
    a.byRock[s.rock][1] += ok;
    ++a.byFace[s.face][0];
    a.byFace[s.face][1] += ok;
  }
  return a;
}

/// The faces the camera sees, by name.
inline std::set<std::string> facesSeen(const Camera& camera, const std::vector<Face>& faces)
{
  std::set<std::string> seen;
  for (const Face& f : faces)
  {
    const Vec3 centre = f.corner + 0.5 * f.u + 0.5 * f.v;
    if (dot(f.outward, camera.position - centre) > 0)
      seen.insert(f.name);
  }
  return seen;
}

/// Runs of one class down a column of the picture (from the top), a pixel
/// outside `counted` Unknown, runs of fewer than `minimum` pixels dropped
/// (anti-aliased edges).
inline std::vector<std::pair<int, int>> columnRuns(
  const Picture& picture, int x, const std::vector<Vec3>& colors, double veil, const Counted& counted, int minimum = 2)
{
  std::vector<std::pair<int, int>> runs; // class, length
  for (int y = picture.height - 1; y >= 0; --y)
  {
    const int c = counted(x + 0.5, y + 0.5) ? classify(picture.at(x, y), colors, veil) : Unknown;
    if (!runs.empty() && runs.back().first == c)
      ++runs.back().second;
    else
      runs.push_back({ c, 1 });
  }
  std::vector<std::pair<int, int>> kept;
  for (const auto& r : runs)
    if (r.second >= minimum)
    {
      if (!kept.empty() && kept.back().first == r.first)
        kept.back().second += r.second;
      else
        kept.push_back(r);
    }
  return kept;
}

/// Down every column: a rock right above a run of at least `gap` background
/// pixels right above a rock. The pairs (upper, lower) of rock indices
/// found, with the number of columns that show each.
inline std::map<std::pair<int, int>, int> gapsBetweenRocks(
  const Picture& picture, const std::vector<Vec3>& colors, double veil, int gap, const Counted& counted)
{
  std::map<std::pair<int, int>, int> pairs;
  for (int x = 0; x < picture.width; ++x)
  {
    const auto runs = columnRuns(picture, x, colors, veil, counted);
    for (std::size_t k = 1; k + 1 < runs.size(); ++k)
      if (runs[k].first == Background && runs[k].second >= gap && runs[k - 1].first >= 0 && runs[k + 1].first >= 0)
        ++pairs[{ runs[k - 1].first, runs[k + 1].first }];
  }
  return pairs;
}

/// The exploded view's order, down every column where `counted`: each
/// rock (of one series, `byAge` its rocks from the oldest) right above a
/// run of background right above the rock one older, in at least 5
/// columns, and at most 2 columns of an older rock above a younger.
inline void expectGapsInAgeOrder(const Picture& picture, const Rocks& rocks, const std::vector<int>& byAge, const Counted& counted)
{
  const auto pairs = gapsBetweenRocks(picture, rocks.colors, 0.0, 3, counted);
  std::ostringstream seen;
  for (const auto& [pair, columns] : pairs)
    seen << " " << rocks.names[pair.first] << "/" << rocks.names[pair.second] << " in " << columns << " columns;";
  std::cout << "rock / background / rock down the columns:" << seen.str() << "\n";
  for (std::size_t age = 1; age < byAge.size(); ++age)
  {
    const auto found = pairs.find({ byAge[age], byAge[age - 1] });
    EXPECT_TRUE(found != pairs.end() && found->second >= 5)
      << "no background between " << rocks.names[byAge[age]] << " and " << rocks.names[byAge[age - 1]]
      << " below it:" << seen.str();
  }
  int upsideDown = 0;
  for (const auto& [pair, columns] : pairs)
    if (rocks.ages[pair.first] < rocks.ages[pair.second])
      upsideDown += columns;
  EXPECT_LE(upsideDown, 2) << "older rocks above younger ones:" << seen.str();
}

/// Count of pixels of each class (rock index, Background, Unknown).
inline std::map<int, int> classCounts(const Picture& picture, const std::vector<Vec3>& colors, double veil)
{
  std::map<int, int> counts;
  for (int y = 0; y < picture.height; ++y)
    for (int x = 0; x < picture.width; ++x)
      ++counts[classify(picture.at(x, y), colors, veil)];
  return counts;
}

/// The rows (from the bottom) of the lowest and highest pixel that shows a
/// rock where `counted`; {-1, -1} when none does.
inline std::array<int, 2> rockRows(const Picture& picture, const std::vector<Vec3>& colors, double veil, const Counted& counted)
{
  std::array<int, 2> rows = { -1, -1 };
  for (int y = 0; y < picture.height; ++y)
    for (int x = 0; x < picture.width; ++x)
      if (counted(x + 0.5, y + 0.5) && classify(picture.at(x, y), colors, veil) >= 0)
      {
        if (rows[0] < 0)
          rows[0] = y;
        rows[1] = y;
        break;
      }
  return rows;
}
}
