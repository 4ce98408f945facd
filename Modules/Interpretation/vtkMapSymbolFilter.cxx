#include "vtkMapSymbolFilter.h"

#include "PolylineFilters.h"
#include "StrokePolyData.h"
#include "SymbolGroups.h"
#include "SymbolInterpretation.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkMapSymbolFilter);

struct vtkMapSymbolFilter::Internals
{
  geosketch::SymbolGroupReader Reader;
};

namespace
{
constexpr double Pi = 3.14159265358979323846;

/// The horizontal unit toward a fault's hanging wall where the trace
/// passes nearest to p.
geosketch::Point2 towardHangingWall(const geosketch::Polyline2& trace, const geosketch::Point2& p, geosketch::Side side)
{
  const std::size_t i = geosketch::nearestSegment(trace, p);
  const geosketch::Point2 along = i < trace.size() ? geosketch::Point2((trace[i + 1] - trace[i]).normalized()) : geosketch::Point2(1, 0);
  const geosketch::Point2 left(-along.y(), along.x());
  return side == geosketch::Side::Right ? geosketch::Point2(-left) : left;
}
}

vtkMapSymbolFilter::vtkMapSymbolFilter()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
}

vtkMapSymbolFilter::~vtkMapSymbolFilter() = default;

int vtkMapSymbolFilter::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* symbolsOut = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* tracesOut = vtkPolyData::GetData(outputVector, 1);
  this->NumberOfRecognizedSymbols = this->NumberOfUnrecognizedGroups = 0;
  this->NumberOfGroupsRead = this->NumberOfGroupsKept = 0;
  this->LastError.clear();
  geosketch::MapDocument document;
  std::vector<geosketch::InterpretedSymbol> read;
  try
  {
    document = geosketch::mapDocumentFromPolyData(input, "strokes");
    this->Internal->Reader.beginPass();
    for (const geosketch::SymbolGroup& group : geosketch::groupSymbolStrokes(document.strokes))
      read.push_back(this->Internal->Reader.read(document, group));
  }
  catch (const std::exception& e)
  {
    this->LastError = e.what();
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  this->NumberOfGroupsRead = static_cast<int>(this->Internal->Reader.readInPass());
  this->NumberOfGroupsKept = static_cast<int>(this->Internal->Reader.keptInPass());

  const double top = document.map.top;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkStringArray> type, best, hangingWall;
  type->SetName("type");
  best->SetName("best");
  hangingWall->SetName("hanging_wall");
  vtkNew<vtkDoubleArray> score, dip, dipDirection, normal, strike;
  score->SetName("score");
  dip->SetName("dip");
  dipDirection->SetName("dip_direction");
  normal->SetName("normal");
  normal->SetNumberOfComponents(3);
  strike->SetName("strike");
  strike->SetNumberOfComponents(3);
  vtkNew<vtkIntArray> firstStroke;
  firstStroke->SetName("first_stroke");
  vtkNew<vtkPoints> tracePoints;
  vtkNew<vtkCellArray> traces;
  vtkNew<vtkStringArray> traceType;
  traceType->SetName("type");
  vtkNew<vtkIntArray> traceStroke;
  traceStroke->SetName("first_stroke");

  for (const geosketch::InterpretedSymbol& s : read)
  {
    const geosketch::RecognizedSymbol& r = s.recognition;
    const bool recognized = r.recognized;
    recognized ? ++this->NumberOfRecognizedSymbols : ++this->NumberOfUnrecognizedGroups;
    geosketch::Point2 at = r.at;
    if (!recognized)
    {
      // (The middle of the group's strokes.)
      geosketch::Point2 sum = geosketch::Point2::Zero();
      std::size_t n = 0;
      for (int i : s.group.strokes)
        for (const geosketch::Point2& p : document.strokes[static_cast<std::size_t>(i)].points)
          sum += p, ++n;
      at = n ? geosketch::Point2(sum / static_cast<double>(n)) : at;
    }
    verts->InsertNextCell(1);
    verts->InsertCellPoint(points->InsertNextPoint(at.x(), at.y(), top));
    type->InsertNextValue(recognized ? geosketch::structureTypeName(r.type) : "unrecognized");
    best->InsertNextValue(r.candidates.empty() ? "" : geosketch::structureTypeName(r.type));
    score->InsertNextValue(r.candidates.empty() ? nan : r.score);
    firstStroke->InsertNextValue(s.group.strokes.empty() ? -1 : s.group.strokes.front());
    const bool fault = recognized && geosketch::isFault(r.type);
    hangingWall->InsertNextValue(
      fault ? (r.hangingWall == geosketch::Side::Left ? "left" : r.hangingWall == geosketch::Side::Right ? "right" : "") : "");
    dipDirection->InsertNextValue(recognized && r.type == geosketch::StructureType::DipStrike ? r.dipDirection : nan);
    // The plane: a dip-strike's bedding, a fault's surface.
    double n[3] = { 0, 0, 0 }, t[3] = { 0, 0, 0 };
    double dipValue = nan;
    if (s.structure && geosketch::symbolNeedsDip(r.type))
    {
      dipValue = s.structure->dip;
      geosketch::Point2 down; // horizontal, down the dip
      if (r.type == geosketch::StructureType::DipStrike)
      {
        const double a = r.dipDirection * Pi / 180.0;
        down = geosketch::Point2(std::sin(a), std::cos(a));
      }
      else
        down = towardHangingWall(s.structure->trace, at, r.hangingWall);
      const double d = dipValue * Pi / 180.0;
      n[0] = std::sin(d) * down.x(), n[1] = std::sin(d) * down.y(), n[2] = std::cos(d);
      t[0] = -down.y(), t[1] = down.x(); // (right-hand rule: the dip 90 degrees clockwise of it)
    }
    dip->InsertNextValue(dipValue);
    normal->InsertNextTuple(n);
    strike->InsertNextTuple(t);
    if (recognized && geosketch::symbolHasBaseStroke(r.type))
    {
      const geosketch::Polyline2& trace = s.structure ? s.structure->trace : r.trace;
      traces->InsertNextCell(static_cast<vtkIdType>(trace.size()));
      for (const geosketch::Point2& p : trace)
        traces->InsertCellPoint(tracePoints->InsertNextPoint(p.x(), p.y(), top));
      traceType->InsertNextValue(geosketch::structureTypeName(r.type));
      traceStroke->InsertNextValue(s.group.strokes.front());
    }
  }
  symbolsOut->Initialize();
  symbolsOut->SetPoints(points);
  symbolsOut->SetVerts(verts);
  vtkPointData* pd = symbolsOut->GetPointData();
  pd->AddArray(type);
  pd->AddArray(best);
  pd->AddArray(score);
  pd->AddArray(dip);
  pd->AddArray(dipDirection);
  pd->AddArray(hangingWall);
  pd->AddArray(normal);
  pd->AddArray(strike);
  pd->AddArray(firstStroke);
  pd->SetActiveNormals("normal");
  tracesOut->Initialize();
  tracesOut->SetPoints(tracePoints);
  tracesOut->SetLines(traces);
  tracesOut->GetCellData()->AddArray(traceType);
  tracesOut->GetCellData()->AddArray(traceStroke);
  return 1;
}

void vtkMapSymbolFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfRecognizedSymbols: " << this->NumberOfRecognizedSymbols << "\n";
  os << indent << "NumberOfUnrecognizedGroups: " << this->NumberOfUnrecognizedGroups << "\n";
  os << indent << "NumberOfGroupsRead: " << this->NumberOfGroupsRead << "\n";
  os << indent << "NumberOfGroupsKept: " << this->NumberOfGroupsKept << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
