// One case of FuzzRockSolids: a small map document, its geologic model, and
// rockSolids (RockSolids.h) on a grid of a few points along each axis.
//
// The case comes from the fuzzer's bytes (FuzzBytes.h), or is a map
// document when the input begins with "{" (kept reproducers are such
// documents; its key "fuzz" holds the options, see rockCaseFromDocument).
// From bytes: a rectangle 10 to 2500 wide, at the origin or far from it
// (UTM coordinates: up to 7000 times its size), 5% to 100% of its width
// deep; rocks A to E, some with a thickness; up to four contacts (straight
// or wavy lines across the map, or closed loops inside it), each closing a
// region of the next rock or, sometimes, of any rock (so rules get broken
// too); one to three planar or folded structures (dip-strike, anticline,
// syncline, dome, basin); at most two faults (normal or reverse, across the
// map or ending inside it, with or without a throw). The document goes
// through the writer and the reader (formatMapDocument, parseMapDocument),
// so it is one a user could save; the reader's refusal skips the case.
// Options: 6 to 20 grid points along each axis, the coarse step of the
// narrow-band sampling (1 to 8), a vertical cut along a line across the
// map, one or four threads.
//
// What must hold: rockSolids returns, or refuses with std::invalid_argument
// or std::runtime_error (a message; printed the first time it is seen);
// every solid is a rock of the model in its series, closed, oriented and
// 2-manifold (MeshChecks.h), inside the model box; when every oldest series
// was built (no point is Undecided) the volumes add up to the box's, or to
// the part the cut keeps, to 1e-9 of the box (with a cut through nodes of
// the grid, to what moving its face by 1e-3 of a spacing allows); on four
// threads the solids are the same, point for point.
//
// rockFuzzCase returns "" when all holds, or what failed with the case as a
// document that replays it.
#pragma once

#include "DocumentError.h"
#include "FuzzBytes.h"
#include "GeologicModel.h"
#include "MapDocumentIO.h"
#include "MapInterpretation.h"
#include "MeshChecks.h"
#include "PolylineCut.h"
#include "RockSolids.h"
#include "ThreadedFor.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace geosketch::fuzz
{
namespace rockcase
{
/// A polyline across the map: through the point at `offset` (0..1) along
/// the normal of direction `angle`, from beyond one side to beyond the other.
inline Polyline2 lineAcross(const Box2& b, double angle, double offset, int points, double wave, double waves)
{
  const Point2 centre(0.5 * (b.xmin + b.xmax), 0.5 * (b.ymin + b.ymax));
  const Point2 direction(std::cos(angle), std::sin(angle)), normal(-direction.y(), direction.x());
  const double half = 0.5 * std::hypot(b.width(), b.height());
  const double across = std::abs(normal.x()) * b.width() + std::abs(normal.y()) * b.height();
  const Point2 through = centre + (offset - 0.5) * across * normal;
  Polyline2 line;
  for (int i = 0; i < points; ++i)
  {
    const double t = -1.1 + 2.2 * i / (points - 1);
    line.push_back(through + t * half * direction + wave * std::sin(waves * M_PI * (t + 1.1) / 2.2) * normal);
  }
  return line;
}

/// The area of the rectangle on the left of the line a -> b (not the
/// right-hand side a PolylineCut removes).
inline double areaLeftOf(const Box2& r, const Point2& a, const Point2& b)
{
  std::vector<Point2> in = { { r.xmin, r.ymin }, { r.xmax, r.ymin }, { r.xmax, r.ymax }, { r.xmin, r.ymax } }, out;
  auto side = [&](const Point2& p) { return (b - a).x() * (p - a).y() - (b - a).y() * (p - a).x(); };
  for (std::size_t i = 0; i < in.size(); ++i)
  {
    const Point2 &p = in[i], &q = in[(i + 1) % in.size()];
    const double sp = side(p), sq = side(q);
    if (sp >= 0)
      out.push_back(p);
    if ((sp >= 0) != (sq >= 0))
      out.push_back(p + sp / (sp - sq) * (q - p));
  }
  double area = 0;
  for (std::size_t i = 0; i < out.size(); ++i)
    area += out[i].x() * out[(i + 1) % out.size()].y() - out[(i + 1) % out.size()].x() * out[i].y();
  return 0.5 * std::abs(area);
}

/// Prints a note the first time it is given (how often the kernel refuses,
/// and with what message, is worth knowing; it is not a finding).
inline void noteOnce(const std::string& note)
{
  static std::mutex lock;
  static std::set<std::string> seen;
  std::lock_guard<std::mutex> hold(lock);
  if (seen.insert(note).second)
    std::fprintf(stderr, "FuzzRockSolids: %s\n", note.c_str());
}
}

/// What a case asks of rockSolids besides the model.
struct RockFuzzOptions
{
  int nx = 12, ny = 12, nz = 12;
  int coarseStep = 1;
  bool threads = false;
  Polyline2 cut; // two points, or none
};

/// The case of bytes that are not a document: the map, the options.
inline MapDocument rockCaseFromBytes(const std::uint8_t* data, std::size_t size, RockFuzzOptions& options)
{
  using namespace rockcase;
  FuzzBytes in(data, size); // (read in statements of their own: the order of a call's arguments is the compiler's)
  MapDocument doc;
  const double width = in.pick({ 1000.0, 400.0, 2500.0, 10.0 });
  const double height = width * in.pick({ 1.0, 0.6, 1.5, 0.2 });
  // At the origin or far from it, as UTM coordinates are (up to 7000 times
  // the map's size: beyond, the points' own rounding shows in 1e-9 of the
  // volume).
  const double x0 = width * in.pick({ 0.0, -0.5, 350.0 }), y0 = height * in.pick({ 0.0, 2.0, 7000.0 });
  doc.map.bounds = { x0, y0, x0 + width, y0 + height };
  doc.map.top = in.pick({ 0.0, 250.0, -100.0 });
  const double depth = width * in.pick({ 0.4, 0.2, 1.0, 0.05 });
  doc.map.bottom = doc.map.top - depth;
  doc.map.baseRock = "A";
  const Box2& b = doc.map.bounds;
  const double diagonal = std::hypot(width, height);
  const std::vector<std::string> names = { "A", "B", "C", "D", "E" };
  for (const std::string& name : names)
  {
    RockLegend rock;
    rock.name = name;
    if (in.flag())
      rock.thickness = depth * in.pick({ 0.1, 0.25, 0.05 });
    doc.rocks.push_back(rock);
  }
  auto mapPoint = [&](double u, double v) { return Point2(b.xmin + u * width, b.ymin + v * height); };

  const int contacts = in.range(0, 4);
  for (int c = 0; c < contacts; ++c)
  {
    Stroke s;
    s.pen = Pen::Contact;
    const int kind = in.range(0, 2);
    if (kind == 2)
    {
      const double u = 0.2 + 0.6 * in.unit(), v = 0.2 + 0.6 * in.unit();
      const Point2 centre = mapPoint(u, v);
      const double rx = (0.05 + 0.25 * in.unit()) * width, ry = (0.05 + 0.25 * in.unit()) * height;
      for (int i = 0; i <= 16; ++i)
        s.points.push_back(centre + Point2(rx * std::cos(2 * M_PI * i / 16), ry * std::sin(2 * M_PI * i / 16)));
    }
    else
    {
      const double angle = M_PI * in.unit(), offset = 0.1 + 0.8 * in.unit();
      const double wave = kind == 1 ? in.pick({ 0.02, 0.1, 0.2 }) * diagonal : 0.0;
      s.points = lineAcross(b, angle, offset, kind == 1 ? 9 : 2, wave, in.range(1, 3));
    }
    s.rock = in.range(0, 3) == 0 ? names[static_cast<std::size_t>(in.range(0, 4))] : names[static_cast<std::size_t>(c + 1)];
    s.side = in.pick({ Side::Left, Side::Right, Side::Unspecified });
    doc.strokes.push_back(s);
  }

  const int structures = in.range(1, 3);
  for (int k = 0; k < structures; ++k)
  {
    Structure st;
    st.type = in.pick({ StructureType::DipStrike, StructureType::Anticline, StructureType::Syncline, StructureType::Dome,
      StructureType::Basin });
    if (st.type == StructureType::Anticline || st.type == StructureType::Syncline)
    {
      const double angle = M_PI * in.unit(), offset = 0.1 + 0.8 * in.unit();
      st.trace = lineAcross(b, angle, offset, in.range(2, 3), 0.0, 1);
    }
    else
    {
      const double u = 0.1 + 0.8 * in.unit(), v = 0.1 + 0.8 * in.unit();
      st.at = mapPoint(u, v);
    }
    st.dip = 5 + 80 * in.unit();
    st.dipDirection = 360 * in.unit();
    st.limbDip = 10 + 60 * in.unit();
    doc.structures.push_back(st);
  }
  const int faults = in.range(0, 2);
  for (int k = 0; k < faults; ++k)
  {
    Structure st;
    st.type = in.flag() ? StructureType::NormalFault : StructureType::ReverseFault;
    // (Each fault turned and moved by its index: two faults of the same
    // bytes are not one surface twice.)
    const double angle = M_PI * in.unit() + 0.61 * k, offset = std::fmod(0.8 * in.unit() + 0.37 * k, 0.8) + 0.1;
    st.trace = lineAcross(b, angle, offset, in.range(2, 3), 0.0, 1);
    if (in.flag()) // ending inside the map: the throw tapers to zero there
      st.trace.back() = 0.5 * (st.trace.front() + st.trace.back()) + 0.2 * (st.trace.back() - st.trace.front());
    st.dip = 30 + 59 * in.unit();
    st.hangingWall = in.flag() ? Side::Left : Side::Right;
    const double share = in.pick({ 0.0, 0.05, 0.2, 0.5 });
    if (share > 0)
      st.throwValue = share * depth;
    doc.structures.push_back(st);
  }

  options.nx = in.range(6, 20), options.ny = in.range(6, 20), options.nz = in.range(6, 20);
  options.coarseStep = in.pick({ 1, 2, 4, 8 });
  options.threads = in.flag();
  if (in.flag())
  {
    const double angle = 2 * M_PI * in.unit() + 0.3, offset = 0.05 + 0.9 * in.unit();
    options.cut = lineAcross(b, angle, offset, 2, 0.0, 1);
  }
  return doc;
}

/// The case of a map document (an input that begins with "{"): the
/// document as read, and the options of its key "fuzz" (which the reader
/// ignores): {"resolution": [nx, ny, nz], "coarse_step": k, "threads": b,
/// "cut": [[x, y], [x, y]]}; by default 12 x 12 x 12, step 1, one thread,
/// no cut. False when it is not a map document, or too large to be quick
/// (the limits of FuzzModel).
inline bool rockCaseFromDocument(const std::string& text, MapDocument& doc, RockFuzzOptions& options)
{
  try
  {
    doc = parseMapDocument(text, "fuzz.json");
  }
  catch (const DocumentError&)
  {
    return false;
  }
  if (doc.strokes.size() > 12 || doc.structures.size() > 8 ||
    doc.contactObservations.size() + doc.orientationObservations.size() > 60)
    return false;
  for (const auto& stroke : doc.strokes)
    if (stroke.points.size() > 200)
      return false;
  for (const auto& st : doc.structures)
    if (st.trace.size() > 200)
      return false;
  const nlohmann::json all = nlohmann::json::parse(text, nullptr, false);
  if (!all.is_object() || !all.contains("fuzz") || !all["fuzz"].is_object())
    return true;
  const nlohmann::json& f = all["fuzz"];
  auto count = [](const nlohmann::json& v, int fallback)
  { return v.is_number_integer() ? std::clamp(v.get<int>(), 2, 24) : fallback; };
  if (f.contains("resolution") && f["resolution"].is_array() && f["resolution"].size() == 3)
    options.nx = count(f["resolution"][0], options.nx), options.ny = count(f["resolution"][1], options.ny),
    options.nz = count(f["resolution"][2], options.nz);
  if (f.contains("coarse_step") && f["coarse_step"].is_number_integer())
    options.coarseStep = std::clamp(f["coarse_step"].get<int>(), 1, 16);
  if (f.contains("threads") && f["threads"].is_boolean())
    options.threads = f["threads"].get<bool>();
  if (f.contains("cut") && f["cut"].is_array() && f["cut"].size() == 2)
  {
    Polyline2 cut;
    for (const auto& p : f["cut"])
      if (p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number())
        cut.emplace_back(p[0].get<double>(), p[1].get<double>());
    if (cut.size() == 2 && cut[0] != cut[1] && cut[0].allFinite() && cut[1].allFinite())
      options.cut = cut;
  }
  return true;
}

/// The document of a case with its options under "fuzz": an input that
/// replays it.
inline std::string rockCaseDocument(const MapDocument& doc, const RockFuzzOptions& options)
{
  nlohmann::json all = nlohmann::json::parse(formatMapDocument(doc));
  nlohmann::json& f = all["fuzz"];
  f["resolution"] = { options.nx, options.ny, options.nz };
  f["coarse_step"] = options.coarseStep;
  f["threads"] = options.threads;
  if (options.cut.size() == 2)
    f["cut"] = { { options.cut[0].x(), options.cut[0].y() }, { options.cut[1].x(), options.cut[1].y() } };
  return all.dump(1);
}

inline std::string rockFuzzCase(const std::uint8_t* data, std::size_t size)
{
  using namespace rockcase;
  MapDocument doc;
  RockFuzzOptions fuzz;
  if (size > 0 && data[0] == '{')
  {
    if (!rockCaseFromDocument(std::string(reinterpret_cast<const char*>(data), size), doc, fuzz))
      return {};
  }
  else
  {
    doc = rockCaseFromBytes(data, size, fuzz);
    // A document a user could have saved.
    try
    {
      doc = parseMapDocument(formatMapDocument(doc), "fuzz.json");
    }
    catch (const DocumentError&)
    {
      return {};
    }
  }
  RockSolidsOptions options;
  options.nx = fuzz.nx, options.ny = fuzz.ny, options.nz = fuzz.nz;
  options.coarseStep = fuzz.coarseStep;
  const bool threads = fuzz.threads;
  const bool cut = fuzz.cut.size() == 2;
  const Polyline2& cutLine = fuzz.cut;
  const Box2& b = doc.map.bounds;
  // (Written out only for a failure.)
  auto describe = [&]
  {
    std::ostringstream what;
    what << "resolution " << options.nx << "x" << options.ny << "x" << options.nz << ", coarse step " << options.coarseStep
         << (threads ? ", on four threads" : "") << (cut ? ", cut" : "") << "; the case as a document:\n"
         << rockCaseDocument(doc, fuzz);
    return what.str();
  };
  std::optional<PolylineCut> cutter;
  if (cut)
  {
    cutter.emplace(cutLine);
    options.cut = [&](const Point3& x, Eigen::Vector3d* g) { return cutter->value(x, g); };
  }

  const MapInterpretation interpretation = interpretMap(doc);
  GeologicModelOptions modelOptions;
  modelOptions.contactSpacing = 0.05 * doc.map.bounds.diagonal(); // fewer samples: faster runs
  const GeologicModel model = GeologicModel::build(doc, interpretation, nullptr, modelOptions);

  std::vector<RockSolid> solids;
  try
  {
    solids = rockSolids(model, options, sequentialFor);
  }
  catch (const std::invalid_argument& e)
  {
    noteOnce(std::string("refused: ") + e.what());
    return {};
  }
  catch (const std::runtime_error& e)
  {
    noteOnce(std::string("refused: ") + e.what());
    return {};
  }

  const Box3& box = model.box();
  const Point3 extent = box.max - box.min, centre = 0.5 * (box.min + box.max);
  const double boxVolume = extent.prod();
  const int rocks = static_cast<int>(model.rockNames().size());
  double total = 0;
  for (const RockSolid& s : solids)
  {
    if (s.rock < 0 || s.rock >= rocks || s.series != model.seriesOfRock(s.rock))
      return "a solid of rock " + std::to_string(s.rock) + " (series " + std::to_string(s.series) +
        ") that the model does not have: " + describe();
    const std::string name = "rock " + model.rockNames()[static_cast<std::size_t>(s.rock)];
    if (std::string problem = closedSurfaceProblem(s.mesh); !problem.empty())
      return problem + " (" + name + "): " + describe();
    if (std::string problem = outsideProblem(s.mesh, box.min, box.max, 1e-9 * extent.norm()); !problem.empty())
      return problem + " (" + name + "): " + describe();
    const double v = volumeAbout(s.mesh, centre);
    if (v < -1e-9 * boxVolume)
      return "a negative volume " + std::to_string(v) + " (" + name + "): " + describe();
    total += v;
  }
  bool decided = model.numberOfSeries() > 0;
  for (std::size_t s = 0; s < model.numberOfSeries(); ++s)
    if (model.seriesIsOldest(static_cast<int>(s)) && !model.seriesBuilt(static_cast<int>(s)))
      decided = false;
  if (decided)
  {
    // A cut is a plane: its interpolant is itself, and the part kept is
    // exact but where a node of the grid lies within 1e-3 of a spacing of it:
    // there the value is pushed off 0 (CsgTetrahedra.h), and the face moves
    // by up to that much.
    const double kept = cut ? areaLeftOf(b, cutLine[0], cutLine[1]) * extent.z() : boxVolume;
    double tolerance = 1e-9 * boxVolume;
    if (cut)
    {
      const Point3 spacing(extent.x() / (options.nx - 1), extent.y() / (options.ny - 1), extent.z() / (options.nz - 1));
      const double near = 2e-3 * std::max(spacing.x(), spacing.y());
      bool pushed = false;
      for (int j = 0; j < options.ny && !pushed; ++j)
        for (int i = 0; i < options.nx && !pushed; ++i)
          pushed = std::abs(cutter->value(Point2(box.min.x() + i * spacing.x(), box.min.y() + j * spacing.y()))) < near;
      if (pushed)
        tolerance += 2e-3 * spacing.norm() * std::hypot(extent.x(), extent.y()) * extent.z();
    }
    if (!(std::abs(total - kept) <= tolerance))
    {
      std::ostringstream s;
      s.precision(17);
      s << "the solids' volumes add up to " << total << ", not " << kept << " (" << solids.size() << " solids of "
        << rocks << " rocks): " << describe();
      return s.str();
    }
  }
  if (threads)
  {
    const std::vector<RockSolid> four = rockSolids(model, options, geosketch::testing::threadedFor);
    if (four.size() != solids.size())
      return "on four threads, " + std::to_string(four.size()) + " solids instead of " + std::to_string(solids.size()) +
        ": " + describe();
    for (std::size_t k = 0; k < solids.size(); ++k)
      if (four[k].rock != solids[k].rock || !(four[k].mesh.points == solids[k].mesh.points) ||
        !(four[k].mesh.triangles == solids[k].mesh.triangles))
        return "on four threads, solid " + std::to_string(k) + " differs: " + describe();
  }
  return {};
}
}
