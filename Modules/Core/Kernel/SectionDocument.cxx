#include "SectionDocument.h"

#include "JsonFields.h"
#include "TextFile.h"

#include <algorithm>

namespace geosketch
{
namespace
{
using nlohmann::json;
const char* const Format = "geosketch-section/1";

double positive(const JsonFields& f, const json& v, const std::string& ptr)
{
  const double x = f.number(v, ptr);
  if (!(x > 0))
    f.fail(ptr, "must be positive");
  return x;
}

Polyline2 distinctPolyline(const JsonFields& f, const json& v, const std::string& ptr)
{
  Polyline2 points = f.polyline(v, ptr, 2);
  bool distinct = false;
  for (std::size_t k = 1; k < points.size() && !distinct; ++k)
    distinct = points[k] != points[0];
  if (!distinct)
    f.fail(ptr, "a stroke needs at least two distinct points");
  return points;
}

int index(const JsonFields& f, const json& v, const std::string& ptr)
{
  const long long i = f.integer(v, ptr);
  if (i < 0)
    f.fail(ptr, "an index must not be negative");
  return static_cast<int>(i);
}
}

const char* sectionOpName(SectionOp op)
{
  switch (op)
  {
    case SectionOp::Boundary: return "boundary";
    case SectionOp::Redraw: return "redraw";
    case SectionOp::Fold: return "fold";
    case SectionOp::Fault: return "fault";
    case SectionOp::Texture: return "texture";
    case SectionOp::Draw: return "draw";
  }
  return "boundary";
}

const char* drawViewName(DrawView view)
{
  switch (view)
  {
    case DrawView::Top: return "top";
    case DrawView::Front: return "front";
    case DrawView::Side: return "side";
  }
  return "top";
}

SectionDocument parseSectionDocument(
  const std::string& text, const std::string& name, std::vector<std::string>* warnings)
{
  JsonFields f(name, warnings);
  const json root = f.parse(text);
  f.object(root, "");
  const std::string format = f.string(f.required(root, "", "format"), "/format");
  if (format != Format)
    f.fail("/format", "expected \"" + std::string(Format) + "\", found \"" + format + "\"");
  f.warnUnknownKeys(root, "", { "format", "section", "layers", "strokes" });

  SectionDocument doc;
  const json& section = f.object(f.required(root, "", "section"), "/section");
  f.warnUnknownKeys(section, "/section", { "width", "height", "depth" });
  doc.section.width = positive(f, f.required(section, "/section", "width"), "/section/width");
  doc.section.height = positive(f, f.required(section, "/section", "height"), "/section/height");
  doc.section.depth = positive(f, f.required(section, "/section", "depth"), "/section/depth");
  // A section a thousand times longer than high (or the reverse) is a line,
  // not a section: its quality triangles would number in the millions.
  if (std::max(doc.section.width, doc.section.height) > 1000.0 * std::min(doc.section.width, doc.section.height))
    f.fail("/section", "the section must be at most 1000 times as wide as high (or as high as wide), found " +
      std::to_string(doc.section.width) + " by " + std::to_string(doc.section.height));

  if (const json* layers = f.optional(root, "layers"))
  {
    f.array(*layers, "/layers");
    for (std::size_t i = 0; i < layers->size(); ++i)
    {
      const std::string ptr = appendPointer("/layers", i);
      const json& l = f.object((*layers)[i], ptr);
      f.warnUnknownKeys(l, ptr, { "pattern", "color", "opacity" });
      SectionLayer layer;
      if (const json* p = f.optional(l, "pattern"))
        layer.pattern = f.lithology(*p, ptr + "/pattern");
      if (const json* c = f.optional(l, "color"))
        layer.color = f.color(*c, ptr + "/color");
      if (const json* o = f.optional(l, "opacity"))
        layer.opacity = f.numberIn(*o, ptr + "/opacity", 0.0, 1.0);
      doc.layers.push_back(std::move(layer));
    }
  }

  if (const json* strokes = f.optional(root, "strokes"))
  {
    f.array(*strokes, "/strokes");
    for (std::size_t i = 0; i < strokes->size(); ++i)
    {
      const std::string ptr = appendPointer("/strokes", i);
      const json& s = f.object((*strokes)[i], ptr);
      SectionStroke stroke;
      const std::string op = f.choice(f.required(s, ptr, "op"), ptr + "/op",
        { "boundary", "redraw", "fold", "fault", "texture", "draw" });
      if (op == "boundary")
      {
        stroke.op = SectionOp::Boundary;
        f.warnUnknownKeys(s, ptr, { "op", "points" });
      }
      else if (op == "redraw")
      {
        stroke.op = SectionOp::Redraw;
        f.warnUnknownKeys(s, ptr, { "op", "boundary", "points" });
        stroke.boundary = index(f, f.required(s, ptr, "boundary"), ptr + "/boundary");
      }
      else if (op == "fold")
      {
        stroke.op = SectionOp::Fold;
        f.warnUnknownKeys(s, ptr, { "op", "points", "boundaries" });
        if (const json* b = f.optional(s, "boundaries"))
        {
          f.array(*b, ptr + "/boundaries");
          stroke.allBoundaries = false;
          for (std::size_t k = 0; k < b->size(); ++k)
            stroke.boundaries.push_back(index(f, (*b)[k], appendPointer(ptr + "/boundaries", k)));
        }
      }
      else if (op == "fault")
      {
        stroke.op = SectionOp::Fault;
        f.warnUnknownKeys(s, ptr, { "op", "points", "force" });
        const std::string fptr = ptr + "/force";
        const json& force = f.array(f.required(s, ptr, "force"), fptr);
        if (force.size() != 2)
          f.fail(fptr, "expected a vector [[x0, y0], [x1, y1]], found an array of " +
              std::to_string(force.size()));
        stroke.forceFrom = f.point(force[0], fptr + "/0");
        stroke.forceTo = f.point(force[1], fptr + "/1");
        if (stroke.forceFrom == stroke.forceTo)
          f.fail(fptr, "the force vector has zero length");
      }
      else if (op == "texture")
      {
        stroke.op = SectionOp::Texture;
        f.warnUnknownKeys(s, ptr, { "op", "layer", "guides" });
        stroke.layer = index(f, f.required(s, ptr, "layer"), ptr + "/layer");
        const std::string gptr = ptr + "/guides";
        const json& guides = f.array(f.required(s, ptr, "guides"), gptr);
        if (guides.empty() || guides.size() > 2)
          f.fail(gptr, "expected one or two guide polylines, found " + std::to_string(guides.size()));
        for (std::size_t k = 0; k < guides.size(); ++k)
          stroke.guides.push_back(distinctPolyline(f, guides[k], appendPointer(gptr, k)));
      }
      else
      {
        stroke.op = SectionOp::Draw;
        f.warnUnknownKeys(s, ptr, { "op", "view", "points", "color", "width" });
        const std::string view =
          f.choice(f.required(s, ptr, "view"), ptr + "/view", { "top", "front", "side" });
        stroke.view = view == "top" ? DrawView::Top : view == "front" ? DrawView::Front : DrawView::Side;
        if (const json* c = f.optional(s, "color"))
          stroke.color = f.color(*c, ptr + "/color");
        if (const json* w = f.optional(s, "width"))
          stroke.width = positive(f, *w, ptr + "/width");
      }
      if (stroke.op != SectionOp::Texture)
        stroke.points = distinctPolyline(f, f.required(s, ptr, "points"), ptr + "/points");
      doc.strokes.push_back(std::move(stroke));
    }
  }
  return doc;
}

SectionDocument readSectionDocument(const std::string& path, std::vector<std::string>* warnings)
{
  return parseSectionDocument(readTextFile(path), path, warnings);
}

std::string formatSectionDocument(const SectionDocument& doc)
{
  auto polyline = [](const Polyline2& points)
  {
    json out = json::array();
    for (const auto& p : points)
      out.push_back({ p.x(), p.y() });
    return out;
  };
  json root;
  root["format"] = Format;
  root["section"] = { { "width", doc.section.width }, { "height", doc.section.height },
    { "depth", doc.section.depth } };
  json layers = json::array();
  for (const auto& l : doc.layers)
  {
    json layer = json::object();
    if (l.pattern)
      layer["pattern"] = *l.pattern;
    if (l.color)
      layer["color"] = *l.color;
    layer["opacity"] = l.opacity;
    layers.push_back(layer);
  }
  root["layers"] = layers;
  json strokes = json::array();
  for (const auto& s : doc.strokes)
  {
    json stroke = { { "op", sectionOpName(s.op) } };
    switch (s.op)
    {
      case SectionOp::Boundary: break;
      case SectionOp::Redraw: stroke["boundary"] = s.boundary; break;
      case SectionOp::Fold:
        if (!s.allBoundaries)
          stroke["boundaries"] = s.boundaries;
        break;
      case SectionOp::Fault:
        stroke["force"] = { { s.forceFrom.x(), s.forceFrom.y() }, { s.forceTo.x(), s.forceTo.y() } };
        break;
      case SectionOp::Texture:
      {
        stroke["layer"] = s.layer;
        json guides = json::array();
        for (const auto& g : s.guides)
          guides.push_back(polyline(g));
        stroke["guides"] = guides;
        break;
      }
      case SectionOp::Draw:
        stroke["view"] = drawViewName(s.view);
        stroke["color"] = s.color;
        stroke["width"] = s.width;
        break;
    }
    if (s.op != SectionOp::Texture)
      stroke["points"] = polyline(s.points);
    strokes.push_back(stroke);
  }
  root["strokes"] = strokes;
  return root.dump(1) + "\n";
}

void writeSectionDocument(const SectionDocument& document, const std::string& path)
{
  writeTextFileAtomically(path, formatSectionDocument(document));
}
}
