#include "SymbolInterpretation.h"

#include "PolylineFilters.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace geosketch
{
namespace
{
std::string strokeList(const std::vector<int>& strokes)
{
  std::ostringstream out;
  if (strokes.empty())
    return "none";
  out << strokes.front();
  if (strokes.size() > 1)
    out << ".." << strokes.back();
  return out.str();
}
}

InterpretedSymbol interpretSymbolGroup(const std::vector<Stroke>& strokes, const SymbolGroup& group, const MapFrame& map,
  const AngleReaderFunction& readAngle)
{
  InterpretedSymbol out;
  out.group = group;
  auto stroke = [&](int i) -> const Stroke&
  {
    if (i < 0 || static_cast<std::size_t>(i) >= strokes.size())
      throw std::invalid_argument("interpretSymbolGroup: stroke " + std::to_string(i) + " is not in the document");
    return strokes[static_cast<std::size_t>(i)];
  };
  std::vector<Polyline2> fixedPart;
  std::optional<Polyline2> base;
  for (int i : group.strokes)
  {
    const Stroke& s = stroke(i);
    if (s.pen == Pen::Base)
    {
      if (!base)
        base = s.points;
      else
        out.warnings.push_back("symbol strokes " + strokeList(group.strokes) + ": more than one base stroke; stroke " +
          std::to_string(i) + " is not used");
    }
    else
      fixedPart.push_back(s.points);
  }
  const std::string name = "symbol strokes " + strokeList(group.strokes);
  double length = 0;
  for (const Polyline2& p : fixedPart)
    length += polylineLength(p);
  if (!(length > 0))
  {
    out.warnings.push_back(name + ": no fixed part (pen \"symbol\") to recognize");
    return out;
  }
  try
  {
    out.recognition = SymbolRecognizer::standard().recognize(fixedPart, base ? &*base : nullptr);
  }
  catch (const std::invalid_argument& e) // (strokes with no measurable extent)
  {
    out.warnings.push_back(name + " cannot be recognized: " + e.what());
    return out;
  }
  const RecognizedSymbol& r = out.recognition;
  if (!r.recognized)
  {
    std::ostringstream message;
    message << name << " not recognized (nearest: " << structureTypeName(r.type) << ", score " << r.score << ")";
    out.warnings.push_back(message.str());
    return out;
  }
  Structure st;
  st.type = r.type;
  st.at = r.at;
  st.trace = simplifyPolyline(r.trace, TraceTolerance * map.bounds.diagonal());
  st.dipDirection = r.dipDirection;
  st.hangingWall = r.hangingWall;
  if (!symbolNeedsDip(r.type) && !group.angleStrokes.empty())
    out.warnings.push_back("angle strokes " + strokeList(group.angleStrokes) + " follow " + name + " (" +
      structureTypeName(r.type) + "), which needs no dip; not used");
  if (symbolNeedsDip(r.type))
  {
    if (group.angleStrokes.empty())
    {
      out.warnings.push_back(name + " (" + structureTypeName(r.type) + "): dip missing (no angle strokes after it); not used");
      return out;
    }
    std::vector<Polyline2> angleStrokes;
    for (int i : group.angleStrokes)
      angleStrokes.push_back(stroke(i).points);
    try
    {
      out.angle = readAngle(angleStrokes);
    }
    catch (const std::runtime_error& e) // (the reader's model missing: an installation's fault, said so)
    {
      AngleReading none;
      none.problem = std::string("the angle reader is not available: ") + e.what();
      out.angle = none;
    }
    if (!out.angle->value)
    {
      out.warnings.push_back(name + " (" + structureTypeName(r.type) + "): the dip in angle strokes " +
        strokeList(group.angleStrokes) + " cannot be read (" + out.angle->problem + "); not used");
      return out;
    }
    st.dip = *out.angle->value;
  }
  out.structure = st;
  return out;
}

SymbolGroupReader::SymbolGroupReader(AngleReaderFunction readAngle)
  : ReadAngle(readAngle ? std::move(readAngle) : AngleReaderFunction(readHandwrittenAngle))
{
}

void SymbolGroupReader::beginPass()
{
  // (What the last pass read is what this one may keep.)
  Before = std::move(Now);
  Now.clear();
  Read = Kept = 0;
}

InterpretedSymbol SymbolGroupReader::read(const MapDocument& document, const SymbolGroup& group)
{
  std::vector<double> key;
  for (const std::vector<int>* list : { &group.strokes, &group.angleStrokes })
  {
    key.push_back(static_cast<double>(list->size()));
    for (int i : *list)
    {
      const Stroke& s = document.strokes.at(static_cast<std::size_t>(i));
      key.push_back(static_cast<double>(i)); // (the warnings name the strokes)
      key.push_back(static_cast<double>(s.pen));
      key.push_back(static_cast<double>(s.points.size()));
      for (const Point2& p : s.points)
        key.insert(key.end(), { p.x(), p.y() });
    }
  }
  // (The frame decides the trace's simplification.)
  const Box2& b = document.map.bounds;
  key.insert(key.end(), { b.xmin, b.ymin, b.xmax, b.ymax });
  auto found = Now.find(key);
  if (found == Now.end())
  {
    const auto before = Before.find(key);
    if (before != Before.end())
    {
      found = Now.emplace(key, before->second).first;
      ++Kept;
    }
    else
    {
      found = Now.emplace(key, interpretSymbolGroup(document.strokes, group, document.map, ReadAngle)).first;
      ++Read;
    }
  }
  return found->second;
}
}
