#include "MapDocumentIO.h"

#include "JsonFields.h"
#include "TextFile.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace geosketch
{
namespace
{
using nlohmann::json;

const char* const Format = "geosketch-map/1";
/// Width and height of the map relative to its coordinates' magnitude.
constexpr double MinimumMapExtent = 1e-6;

Side readSide(const JsonFields& f, const json& value, const std::string& ptr)
{
  return f.choice(value, ptr, { "left", "right" }) == "left" ? Side::Left : Side::Right;
}

void readMap(const JsonFields& f, const json& root, MapDocument& doc)
{
  const std::string ptr = "/map";
  const json& map = f.object(f.required(root, "", "map"), ptr);
  f.warnUnknownKeys(map, ptr, { "bounds", "top", "bottom", "base_rock" });
  const std::string bptr = ptr + "/bounds";
  const json& bounds = f.array(f.required(map, ptr, "bounds"), bptr);
  if (bounds.size() != 4)
    f.fail(bptr, "expected [xmin, ymin, xmax, ymax], found an array of " +
        std::to_string(bounds.size()));
  Box2& b = doc.map.bounds;
  b.xmin = f.number(bounds[0], bptr + "/0");
  b.ymin = f.number(bounds[1], bptr + "/1");
  b.xmax = f.number(bounds[2], bptr + "/2");
  b.ymax = f.number(bounds[3], bptr + "/3");
  if (!(b.xmin < b.xmax))
    f.fail(bptr, "xmin must be less than xmax");
  if (!(b.ymin < b.ymax))
    f.fail(bptr, "ymin must be less than ymax");
  // A map too narrow for double precision cannot hold a contacts graph.
  const double scale = std::max({ 1.0, std::abs(b.xmin), std::abs(b.xmax), std::abs(b.ymin), std::abs(b.ymax) });
  if (b.width() < MinimumMapExtent * scale || b.height() < MinimumMapExtent * scale)
    f.fail(bptr, "the map is too small: width and height must be at least " +
        std::to_string(MinimumMapExtent) + " times the largest coordinate magnitude (or 1)");
  if (const json* top = f.optional(map, "top"))
    doc.map.top = f.number(*top, ptr + "/top");
  doc.map.bottom = f.number(f.required(map, ptr, "bottom"), ptr + "/bottom");
  if (!(doc.map.bottom < doc.map.top))
    f.fail(ptr + "/bottom", "bottom must be below top");
  if (const json* base = f.optional(map, "base_rock"))
    doc.map.baseRock = f.nonEmptyString(*base, ptr + "/base_rock");
}

void readRocks(const JsonFields& f, const json& root, MapDocument& doc)
{
  const json* rocks = f.optional(root, "rocks");
  if (!rocks)
    return;
  f.array(*rocks, "/rocks");
  std::set<std::string> names;
  for (std::size_t i = 0; i < rocks->size(); ++i)
  {
    const std::string ptr = appendPointer("/rocks", i);
    const json& r = f.object((*rocks)[i], ptr);
    f.warnUnknownKeys(r, ptr, { "name", "color", "pattern", "thickness" });
    RockLegend rock;
    rock.name = f.nonEmptyString(f.required(r, ptr, "name"), ptr + "/name");
    if (!names.insert(rock.name).second)
      f.fail(ptr + "/name", "rock \"" + rock.name + "\" is already in the legend");
    if (const json* c = f.optional(r, "color"))
      rock.color = f.color(*c, ptr + "/color");
    if (const json* p = f.optional(r, "pattern"))
      rock.pattern = f.lithology(*p, ptr + "/pattern");
    if (const json* t = f.optional(r, "thickness"))
    {
      const double thickness = f.number(*t, ptr + "/thickness");
      if (!(thickness > 0))
        f.fail(ptr + "/thickness", "thickness must be positive");
      rock.thickness = thickness;
    }
    doc.rocks.push_back(std::move(rock));
  }
}

Pen readPen(const JsonFields& f, const json& value, const std::string& ptr)
{
  const std::string pen = f.choice(value, ptr, { "contact", "symbol", "base", "angle", "cut" });
  if (pen == "contact")
    return Pen::Contact;
  if (pen == "symbol")
    return Pen::Symbol;
  if (pen == "base")
    return Pen::Base;
  if (pen == "angle")
    return Pen::Angle;
  return Pen::Cut;
}

void readStrokes(const JsonFields& f, const json& root, MapDocument& doc)
{
  const json* strokes = f.optional(root, "strokes");
  if (!strokes)
    return;
  f.array(*strokes, "/strokes");
  for (std::size_t i = 0; i < strokes->size(); ++i)
  {
    const std::string ptr = appendPointer("/strokes", i);
    const json& s = f.object((*strokes)[i], ptr);
    Stroke stroke;
    stroke.pen = readPen(f, f.required(s, ptr, "pen"), ptr + "/pen");
    if (stroke.pen == Pen::Contact)
      f.warnUnknownKeys(s, ptr, { "pen", "points", "time", "zoom", "rock", "side", "group" });
    else
      f.warnUnknownKeys(s, ptr, { "pen", "points", "time", "zoom", "group" });
    stroke.points = f.polyline(f.required(s, ptr, "points"), ptr + "/points", 2);
    bool distinct = false;
    for (std::size_t k = 1; k < stroke.points.size() && !distinct; ++k)
      distinct = stroke.points[k] != stroke.points[0];
    if (!distinct)
      f.fail(ptr + "/points", "a stroke needs at least two distinct points");
    if (const json* t = f.optional(s, "time"))
    {
      const std::string tptr = ptr + "/time";
      f.array(*t, tptr);
      if (t->size() != stroke.points.size())
        f.fail(tptr, "expected one time per point (" + std::to_string(stroke.points.size()) +
            "), found " + std::to_string(t->size()));
      for (std::size_t k = 0; k < t->size(); ++k)
      {
        const double v = f.number((*t)[k], appendPointer(tptr, k));
        if (k > 0 && v < stroke.time.back())
          f.fail(appendPointer(tptr, k), "times must not decrease");
        stroke.time.push_back(v);
      }
    }
    if (const json* z = f.optional(s, "zoom"))
    {
      const double zoom = f.number(*z, ptr + "/zoom");
      if (!(zoom > 0))
        f.fail(ptr + "/zoom", "zoom must be positive (map units per screen pixel)");
      stroke.zoom = zoom;
    }
    if (const json* g = f.optional(s, "group"))
      stroke.group = f.integer(*g, ptr + "/group");
    if (stroke.pen == Pen::Contact)
    {
      if (const json* r = f.optional(s, "rock"))
        stroke.rock = f.nonEmptyString(*r, ptr + "/rock");
      if (const json* side = f.optional(s, "side"))
        stroke.side = readSide(f, *side, ptr + "/side");
    }
    doc.strokes.push_back(std::move(stroke));
  }
}

StructureType readStructureType(const JsonFields& f, const json& value, const std::string& ptr)
{
  const std::string t = f.choice(value, ptr,
    { "dip-strike", "anticline", "syncline", "dome", "basin", "normal-fault", "reverse-fault" });
  if (t == "dip-strike")
    return StructureType::DipStrike;
  if (t == "anticline")
    return StructureType::Anticline;
  if (t == "syncline")
    return StructureType::Syncline;
  if (t == "dome")
    return StructureType::Dome;
  if (t == "basin")
    return StructureType::Basin;
  if (t == "normal-fault")
    return StructureType::NormalFault;
  return StructureType::ReverseFault;
}

double normalizedAzimuth(double degrees)
{
  double a = std::fmod(degrees, 360.0);
  if (a < 0)
    a += 360.0;
  return a;
}

Point3 readPoint3(const JsonFields& f, const json& row, const std::string& ptr)
{
  return Point3(f.number(row[0], ptr + "/0"), f.number(row[1], ptr + "/1"),
    f.number(row[2], ptr + "/2"));
}

void readStructures(const JsonFields& f, const json& root, MapDocument& doc)
{
  const json* structures = f.optional(root, "structures");
  if (!structures)
    return;
  f.array(*structures, "/structures");
  for (std::size_t i = 0; i < structures->size(); ++i)
  {
    const std::string ptr = appendPointer("/structures", i);
    const json& s = f.object((*structures)[i], ptr);
    Structure st;
    st.type = readStructureType(f, f.required(s, ptr, "type"), ptr + "/type");
    switch (st.type)
    {
      case StructureType::DipStrike:
      {
        f.warnUnknownKeys(s, ptr, { "type", "at", "dip", "dip_direction", "strike" });
        st.at = f.point(f.required(s, ptr, "at"), ptr + "/at");
        st.dip = f.numberIn(f.required(s, ptr, "dip"), ptr + "/dip", 0.0, 90.0);
        const json* dd = f.optional(s, "dip_direction");
        const json* strike = f.optional(s, "strike");
        if (dd)
          st.dipDirection = f.numberIn(*dd, ptr + "/dip_direction", 0.0, 360.0);
        if (strike)
          st.strike = f.numberIn(*strike, ptr + "/strike", 0.0, 360.0);
        if (!dd && !strike)
          f.fail(ptr, "a dip-strike needs \"dip_direction\" or \"strike\"");
        if (!dd)
          st.dipDirection = normalizedAzimuth(*st.strike + 90.0);
        else if (strike && std::abs(normalizedAzimuth(*st.strike + 90.0 - st.dipDirection)) > 1e-6 &&
          std::abs(normalizedAzimuth(*st.strike + 90.0 - st.dipDirection) - 360.0) > 1e-6)
          f.fail(ptr + "/strike",
            "strike disagrees with dip_direction (right-hand rule: dip direction = strike + 90)");
        break;
      }
      case StructureType::Anticline:
      case StructureType::Syncline:
        f.warnUnknownKeys(s, ptr, { "type", "trace", "limb_dip" });
        st.trace = f.polyline(f.required(s, ptr, "trace"), ptr + "/trace", 2);
        if (const json* l = f.optional(s, "limb_dip"))
          st.limbDip = f.numberIn(*l, ptr + "/limb_dip", 0.0, 90.0);
        break;
      case StructureType::Dome:
      case StructureType::Basin:
        f.warnUnknownKeys(s, ptr, { "type", "at", "limb_dip" });
        st.at = f.point(f.required(s, ptr, "at"), ptr + "/at");
        if (const json* l = f.optional(s, "limb_dip"))
          st.limbDip = f.numberIn(*l, ptr + "/limb_dip", 0.0, 90.0);
        break;
      case StructureType::NormalFault:
      case StructureType::ReverseFault:
      {
        f.warnUnknownKeys(s, ptr, { "type", "trace", "dip", "hanging_wall", "throw", "throw_profile", "surface_points" });
        st.trace = f.polyline(f.required(s, ptr, "trace"), ptr + "/trace", 2);
        st.dip = f.numberIn(f.required(s, ptr, "dip"), ptr + "/dip", 0.0, 90.0);
        st.hangingWall = readSide(f, f.required(s, ptr, "hanging_wall"), ptr + "/hanging_wall");
        if (const json* t = f.optional(s, "throw"))
        {
          const double value = f.number(*t, ptr + "/throw");
          if (value < 0)
            f.fail(ptr + "/throw", "throw must not be negative (the fault type gives the sense)");
          st.throwValue = value;
        }
        if (const json* t = f.optional(s, "throw_profile"))
        {
          // [[z, throw], ...] by increasing z; the throw changing by less
          // than the depth between two entries (else the restoration would
          // fold the hanging wall onto itself).
          const std::string at = ptr + "/throw_profile";
          const json& entries = f.array(*t, at);
          if (entries.size() < 2)
            f.fail(at, "a throw profile needs at least two [z, throw] entries");
          for (std::size_t e = 0; e < entries.size(); ++e)
          {
            const std::string here = at + "/" + std::to_string(e);
            const json& pair = f.array(entries[e], here);
            if (pair.size() != 2)
              f.fail(here, "expected [z, throw]");
            const double z = f.number(pair[0], here + "/0"), value = f.number(pair[1], here + "/1");
            if (value < 0)
              f.fail(here + "/1", "throw must not be negative (the fault type gives the sense)");
            if (!st.throwProfile.empty())
            {
              const auto& [z0, t0] = st.throwProfile.back();
              if (!(z > z0))
                f.fail(here + "/0", "the profile's depths must increase");
              if (!(std::abs(value - t0) < z - z0))
                f.fail(here + "/1", "the throw may change by less than the depth between two entries");
            }
            st.throwProfile.push_back({ z, value });
          }
        }
        if (const json* t = f.optional(s, "surface_points"))
        {
          // [[x, y, z], ...]: points on the fault's surface.
          const std::string at = ptr + "/surface_points";
          const json& points = f.array(*t, at);
          if (points.empty())
            f.fail(at, "surface points, when given, need at least one [x, y, z]");
          for (std::size_t e = 0; e < points.size(); ++e)
          {
            const std::string here = at + "/" + std::to_string(e);
            const json& row = f.array(points[e], here);
            if (row.size() != 3)
              f.fail(here, "expected [x, y, z]");
            st.surfacePoints.push_back(readPoint3(f, row, here));
          }
        }
        break;
      }
    }
    if (!st.trace.empty())
    {
      bool distinct = false;
      for (std::size_t k = 1; k < st.trace.size() && !distinct; ++k)
        distinct = st.trace[k] != st.trace[0];
      if (!distinct)
        f.fail(ptr + "/trace", "a trace needs at least two distinct points");
    }
    doc.structures.push_back(std::move(st));
  }
}

void readColumn(const JsonFields& f, const json& root, MapDocument& doc)
{
  const json* column = f.optional(root, "column");
  if (!column)
    return;
  f.array(*column, "/column");
  std::set<std::string> seriesNames, rockNames;
  for (std::size_t i = 0; i < column->size(); ++i)
  {
    const std::string ptr = appendPointer("/column", i);
    const json& c = f.object((*column)[i], ptr);
    f.warnUnknownKeys(c, ptr, { "series", "rocks", "overlies" });
    ColumnSeries series;
    series.series = f.nonEmptyString(f.required(c, ptr, "series"), ptr + "/series");
    if (!seriesNames.insert(series.series).second)
      f.fail(ptr + "/series", "series \"" + series.series + "\" is listed twice");
    const json& rocks = f.array(f.required(c, ptr, "rocks"), ptr + "/rocks");
    if (rocks.empty())
      f.fail(ptr + "/rocks", "a series needs at least one rock");
    for (std::size_t k = 0; k < rocks.size(); ++k)
    {
      const std::string rptr = appendPointer(ptr + "/rocks", k);
      std::string rock = f.nonEmptyString(rocks[k], rptr);
      if (!rockNames.insert(rock).second)
        f.fail(rptr, "rock \"" + rock + "\" is listed in the column twice");
      series.rocks.push_back(std::move(rock));
    }
    if (const json* o = f.optional(c, "overlies"))
      series.overlies = f.nonEmptyString(*o, ptr + "/overlies");
    doc.column.push_back(std::move(series));
  }
  for (std::size_t i = 0; i < doc.column.size(); ++i)
  {
    const auto& overlies = doc.column[i].overlies;
    if (overlies && !seriesNames.count(*overlies))
      f.fail(appendPointer("/column", i) + "/overlies",
        "no series \"" + *overlies + "\" in the column");
    if (overlies && *overlies == doc.column[i].series)
      f.fail(appendPointer("/column", i) + "/overlies", "a series cannot overlie itself");
  }
}

void readObservations(const JsonFields& f, const json& root, MapDocument& doc)
{
  const json* obs = f.optional(root, "observations");
  if (!obs)
    return;
  const std::string ptr = "/observations";
  f.object(*obs, ptr);
  f.warnUnknownKeys(*obs, ptr, { "contacts", "orientations" });
  if (const json* contacts = f.optional(*obs, "contacts"))
  {
    const std::string cptr = ptr + "/contacts";
    f.array(*contacts, cptr);
    for (std::size_t i = 0; i < contacts->size(); ++i)
    {
      const std::string rptr = appendPointer(cptr, i);
      const json& row = f.array((*contacts)[i], rptr);
      if (row.size() != 4)
        f.fail(rptr, "expected [x, y, z, rock], found an array of " + std::to_string(row.size()));
      ContactObservation o;
      o.position = readPoint3(f, row, rptr);
      o.rock = f.nonEmptyString(row[3], rptr + "/3");
      doc.contactObservations.push_back(std::move(o));
    }
  }
  if (const json* orientations = f.optional(*obs, "orientations"))
  {
    const std::string optr = ptr + "/orientations";
    f.array(*orientations, optr);
    for (std::size_t i = 0; i < orientations->size(); ++i)
    {
      const std::string rptr = appendPointer(optr, i);
      const json& row = f.array((*orientations)[i], rptr);
      if (row.size() != 6)
        f.fail(rptr, "expected [x, y, z, dip, dip_direction, rock], found an array of " +
            std::to_string(row.size()));
      OrientationObservation o;
      o.position = readPoint3(f, row, rptr);
      // Above 90 degrees: overturned bedding (its normal points down).
      o.dip = f.numberIn(row[3], rptr + "/3", 0.0, 180.0);
      o.dipDirection = f.numberIn(row[4], rptr + "/4", 0.0, 360.0);
      o.rock = f.nonEmptyString(row[5], rptr + "/5");
      doc.orientationObservations.push_back(std::move(o));
    }
  }
}
}

MapDocument parseMapDocument(
  const std::string& text, const std::string& name, std::vector<std::string>* warnings)
{
  JsonFields f(name, warnings);
  return parseMapDocumentJson(f.parse(text), name, warnings);
}

MapDocument parseMapDocumentJson(const json& root, const std::string& name, std::vector<std::string>* warnings)
{
  JsonFields f(name, warnings);
  f.object(root, "");
  const std::string format = f.string(f.required(root, "", "format"), "/format");
  if (format != Format)
    f.fail("/format", "expected \"" + std::string(Format) + "\", found \"" + format + "\"");
  f.warnUnknownKeys(
    root, "", { "format", "map", "rocks", "strokes", "structures", "column", "observations" });
  MapDocument doc;
  readMap(f, root, doc);
  readRocks(f, root, doc);
  readStrokes(f, root, doc);
  readStructures(f, root, doc);
  readColumn(f, root, doc);
  readObservations(f, root, doc);
  return doc;
}

MapDocument readMapDocument(const std::string& path, std::vector<std::string>* warnings)
{
  return parseMapDocument(readTextFile(path), path, warnings);
}

namespace
{
json pointJson(const Point2& p)
{
  return json::array({ p.x(), p.y() });
}

json polylineJson(const Polyline2& points)
{
  json out = json::array();
  for (const auto& p : points)
    out.push_back(pointJson(p));
  return out;
}
}

json structureJson(const Structure& s)
{
  json st = { { "type", structureTypeName(s.type) } };
  switch (s.type)
  {
    case StructureType::DipStrike:
      st["at"] = pointJson(s.at);
      st["dip"] = s.dip;
      st["dip_direction"] = s.dipDirection;
      if (s.strike)
        st["strike"] = *s.strike;
      break;
    case StructureType::Anticline:
    case StructureType::Syncline:
      st["trace"] = polylineJson(s.trace);
      st["limb_dip"] = s.limbDip;
      break;
    case StructureType::Dome:
    case StructureType::Basin:
      st["at"] = pointJson(s.at);
      st["limb_dip"] = s.limbDip;
      break;
    case StructureType::NormalFault:
    case StructureType::ReverseFault:
      st["trace"] = polylineJson(s.trace);
      st["dip"] = s.dip;
      st["hanging_wall"] = sideName(s.hangingWall);
      if (s.throwValue)
        st["throw"] = *s.throwValue;
      if (!s.throwProfile.empty())
      {
        json profile = json::array();
        for (const auto& [z, t] : s.throwProfile)
          profile.push_back({ z, t });
        st["throw_profile"] = profile;
      }
      if (!s.surfacePoints.empty())
      {
        json points = json::array();
        for (const Point3& p : s.surfacePoints)
          points.push_back({ p.x(), p.y(), p.z() });
        st["surface_points"] = points;
      }
      break;
  }
  return st;
}

json columnSeriesJson(const ColumnSeries& c)
{
  json series = { { "series", c.series }, { "rocks", c.rocks } };
  if (c.overlies)
    series["overlies"] = *c.overlies;
  return series;
}

json mapDocumentJson(const MapDocument& doc)
{
  json root;
  root["format"] = Format;
  const Box2& b = doc.map.bounds;
  root["map"] = { { "bounds", { b.xmin, b.ymin, b.xmax, b.ymax } }, { "top", doc.map.top },
    { "bottom", doc.map.bottom }, { "base_rock", doc.map.baseRock } };
  if (!doc.rocks.empty())
  {
    json rocks = json::array();
    for (const auto& r : doc.rocks)
    {
      json rock = { { "name", r.name } };
      if (r.color)
        rock["color"] = *r.color;
      if (r.pattern)
        rock["pattern"] = *r.pattern;
      if (r.thickness)
        rock["thickness"] = *r.thickness;
      rocks.push_back(rock);
    }
    root["rocks"] = rocks;
  }
  json strokes = json::array();
  for (const auto& s : doc.strokes)
  {
    json stroke = { { "pen", penName(s.pen) }, { "points", polylineJson(s.points) } };
    if (!s.time.empty())
      stroke["time"] = s.time;
    if (s.zoom)
      stroke["zoom"] = *s.zoom;
    if (s.rock)
      stroke["rock"] = *s.rock;
    if (s.side != Side::Unspecified)
      stroke["side"] = sideName(s.side);
    if (s.group)
      stroke["group"] = *s.group;
    strokes.push_back(stroke);
  }
  root["strokes"] = strokes;
  json structures = json::array();
  for (const auto& s : doc.structures)
    structures.push_back(structureJson(s));
  root["structures"] = structures;
  if (!doc.column.empty())
  {
    json column = json::array();
    for (const auto& c : doc.column)
      column.push_back(columnSeriesJson(c));
    root["column"] = column;
  }
  if (!doc.contactObservations.empty() || !doc.orientationObservations.empty())
  {
    json contacts = json::array(), orientations = json::array();
    for (const auto& o : doc.contactObservations)
      contacts.push_back({ o.position.x(), o.position.y(), o.position.z(), o.rock });
    for (const auto& o : doc.orientationObservations)
      orientations.push_back(
        { o.position.x(), o.position.y(), o.position.z(), o.dip, o.dipDirection, o.rock });
    root["observations"] = { { "contacts", contacts }, { "orientations", orientations } };
  }
  return root;
}

std::string formatMapDocument(const MapDocument& doc)
{
  return mapDocumentJson(doc).dump(1) + "\n";
}

void writeMapDocument(const MapDocument& document, const std::string& path)
{
  writeTextFileAtomically(path, formatMapDocument(document));
}
}
