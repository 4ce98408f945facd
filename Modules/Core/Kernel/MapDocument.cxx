#include "MapDocument.h"

namespace geosketch
{
const char* penName(Pen pen)
{
  switch (pen)
  {
    case Pen::Contact: return "contact";
    case Pen::Symbol: return "symbol";
    case Pen::Base: return "base";
    case Pen::Angle: return "angle";
    case Pen::Cut: return "cut";
  }
  return "contact";
}

const char* sideName(Side side)
{
  switch (side)
  {
    case Side::Left: return "left";
    case Side::Right: return "right";
    case Side::Unspecified: break;
  }
  return "";
}

const char* structureTypeName(StructureType type)
{
  switch (type)
  {
    case StructureType::DipStrike: return "dip-strike";
    case StructureType::Anticline: return "anticline";
    case StructureType::Syncline: return "syncline";
    case StructureType::Dome: return "dome";
    case StructureType::Basin: return "basin";
    case StructureType::NormalFault: return "normal-fault";
    case StructureType::ReverseFault: return "reverse-fault";
  }
  return "dip-strike";
}

bool isFault(StructureType type)
{
  return type == StructureType::NormalFault || type == StructureType::ReverseFault;
}

const RockLegend* MapDocument::findRock(const std::string& name) const
{
  for (const auto& rock : rocks)
    if (rock.name == name)
      return &rock;
  return nullptr;
}

std::optional<CutLine> MapDocument::cutLine() const
{
  for (std::size_t i = strokes.size(); i-- > 0;)
    if (strokes[i].pen == Pen::Cut)
      return CutLine{ i, strokes[i].points };
  return std::nullopt;
}
}
