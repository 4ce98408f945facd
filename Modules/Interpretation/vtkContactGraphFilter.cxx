#include "vtkContactGraphFilter.h"

#include "ContactGraph.h"
#include "MapInterpretation.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkContourTriangulator.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <numeric>

vtkStandardNewMacro(vtkContactGraphFilter);

vtkContactGraphFilter::vtkContactGraphFilter()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
}

namespace
{
std::string stringValue(vtkAbstractArray* array, vtkIdType i)
{
  auto* s = vtkStringArray::SafeDownCast(array);
  return s && i < s->GetNumberOfValues() ? s->GetValue(i) : std::string();
}
}

int vtkContactGraphFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* regionsOut = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* contactsOut = vtkPolyData::GetData(outputVector, 1);
  this->NumberOfRejectedStrokes = 0;
  if (!input)
    return 0;

  vtkDataArray* boundsArray = input->GetFieldData()->GetArray("MapBounds");
  if (!boundsArray || boundsArray->GetNumberOfTuples() * boundsArray->GetNumberOfComponents() < 4)
  {
    vtkErrorMacro(<< "the input has no MapBounds field data (use vtkStrokeSource)");
    return 0;
  }
  // Four values, as one tuple of four components or four tuples of one.
  auto value = [&](int i)
  {
    return boundsArray->GetNumberOfComponents() >= 4 ? boundsArray->GetComponent(0, i)
                                                     : boundsArray->GetComponent(i, 0);
  };
  const geosketch::Box2 box{ value(0), value(1), value(2), value(3) };
  if (!(box.xmin < box.xmax && box.ymin < box.ymax))
  {
    vtkErrorMacro(<< "MapBounds are empty or inverted");
    return 0;
  }
  double top = 0.0;
  if (vtkDataArray* t = input->GetFieldData()->GetArray("MapTop"))
    top = t->GetComponent(0, 0);
  std::string baseRock = "A";
  if (auto* b = vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("BaseRock")))
    if (b->GetNumberOfValues() > 0)
      baseRock = b->GetValue(0);

  vtkCellData* cd = input->GetCellData();
  vtkAbstractArray* pens = cd->GetAbstractArray("Pen");
  vtkAbstractArray* rocks = cd->GetAbstractArray("Rock");
  vtkAbstractArray* sides = cd->GetAbstractArray("Side");
  vtkDataArray* zooms = cd->GetArray("Zoom");
  vtkDataArray* orders = cd->GetArray("Order");
  if (!pens)
  {
    vtkErrorMacro(<< "the input has no Pen cell data (use vtkStrokeSource)");
    return 0;
  }

  // Strokes in drawing order.
  const vtkIdType n = input->GetNumberOfCells();
  std::vector<vtkIdType> cells(static_cast<std::size_t>(n));
  std::iota(cells.begin(), cells.end(), 0);
  if (orders)
    std::stable_sort(cells.begin(), cells.end(),
      [&](vtkIdType a, vtkIdType b) { return orders->GetComponent(a, 0) < orders->GetComponent(b, 0); });

  std::vector<geosketch::Stroke> strokes;
  std::vector<int> orderOf;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c : cells)
  {
    geosketch::Stroke s;
    const std::string pen = stringValue(pens, c);
    s.pen = pen == "contact" ? geosketch::Pen::Contact
      : pen == "symbol"      ? geosketch::Pen::Symbol
      : pen == "base"        ? geosketch::Pen::Base
      : pen == "angle"       ? geosketch::Pen::Angle
                             : geosketch::Pen::Cut;
    input->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double p[3];
      input->GetPoint(ids->GetId(k), p);
      s.points.emplace_back(p[0], p[1]);
    }
    if (rocks && !stringValue(rocks, c).empty())
      s.rock = stringValue(rocks, c);
    const std::string side = sides ? stringValue(sides, c) : std::string();
    s.side = side == "left" ? geosketch::Side::Left
      : side == "right"     ? geosketch::Side::Right
                            : geosketch::Side::Unspecified;
    if (zooms && std::isfinite(zooms->GetComponent(c, 0)) && zooms->GetComponent(c, 0) > 0)
      s.zoom = zooms->GetComponent(c, 0);
    strokes.push_back(std::move(s));
    orderOf.push_back(orders ? static_cast<int>(orders->GetComponent(c, 0)) : static_cast<int>(c));
  }
  geosketch::MapFrame frame;
  frame.bounds = box;
  frame.top = top;
  frame.baseRock = baseRock;
  std::vector<geosketch::StrokeOutcome> outcomes;
  const auto graphPointer = geosketch::buildContactGraph(frame, strokes, outcomes);
  const geosketch::ContactGraph& graph = *graphPointer;

  vtkNew<vtkIntArray> rejected;
  rejected->SetName("RejectedStrokes");
  vtkNew<vtkStringArray> rejectedRules;
  rejectedRules->SetName("RejectedRules");
  for (const auto& outcome : outcomes)
    if (!outcome.accepted)
    {
      ++this->NumberOfRejectedStrokes;
      rejected->InsertNextValue(orderOf[outcome.index]);
      rejectedRules->InsertNextValue(outcome.rule);
      vtkWarningMacro(<< "stroke " << orderOf[outcome.index] << " rejected (" << outcome.rule
                      << "): " << outcome.message);
    }

  // Regions: each face triangulated with its holes.
  vtkNew<vtkPoints> regionPoints;
  regionPoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkStringArray> rockArray;
  rockArray->SetName("rock");
  vtkNew<vtkIntArray> seriesArray, regionArray;
  seriesArray->SetName("series");
  regionArray->SetName("region");
  const auto regions = graph.regions();
  for (std::size_t r = 0; r < regions.size(); ++r)
  {
    vtkNew<vtkPolyData> rings;
    vtkNew<vtkPoints> ringPoints;
    vtkNew<vtkCellArray> ringLines;
    const vtkIdType firstPoint = regionPoints->GetNumberOfPoints();
    for (const auto& ring : regions[r].rings)
    {
      ringLines->InsertNextCell(static_cast<vtkIdType>(ring.size() + 1));
      const vtkIdType start = ringPoints->GetNumberOfPoints();
      for (const auto& p : ring)
      {
        const vtkIdType id = ringPoints->InsertNextPoint(p.x(), p.y(), top);
        regionPoints->InsertNextPoint(p.x(), p.y(), top);
        ringLines->InsertCellPoint(id);
      }
      ringLines->InsertCellPoint(start);
    }
    rings->SetPoints(ringPoints);
    rings->SetLines(ringLines);
    vtkNew<vtkCellArray> triangles;
    const double normal[3] = { 0.0, 0.0, 1.0 };
    vtkContourTriangulator::TriangulateContours(
      rings, 0, ringLines->GetNumberOfCells(), triangles, normal);
    const vtkIdType* pts = nullptr;
    vtkIdType npts = 0;
    for (triangles->InitTraversal(); triangles->GetNextCell(npts, pts);)
    {
      polys->InsertNextCell(npts);
      for (vtkIdType k = 0; k < npts; ++k)
        polys->InsertCellPoint(firstPoint + pts[k]);
      rockArray->InsertNextValue(regions[r].rock);
      seriesArray->InsertNextValue(regions[r].series);
      regionArray->InsertNextValue(static_cast<int>(r));
    }
  }
  regionsOut->SetPoints(regionPoints);
  regionsOut->SetPolys(polys);
  regionsOut->GetCellData()->AddArray(rockArray);
  regionsOut->GetCellData()->AddArray(seriesArray);
  regionsOut->GetCellData()->AddArray(regionArray);

  // Contacts.
  vtkNew<vtkPoints> contactPoints;
  contactPoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> unconformity, strokeArray;
  unconformity->SetName("unconformity");
  strokeArray->SetName("stroke");
  for (const auto& contact : graph.contacts())
  {
    lines->InsertNextCell(static_cast<vtkIdType>(contact.points.size()));
    for (const auto& p : contact.points)
      lines->InsertCellPoint(contactPoints->InsertNextPoint(p.x(), p.y(), top));
    unconformity->InsertNextValue(contact.unconformity ? 1 : 0);
    strokeArray->InsertNextValue(orderOf[contact.stroke]);
  }
  contactsOut->SetPoints(contactPoints);
  contactsOut->SetLines(lines);
  contactsOut->GetCellData()->AddArray(unconformity);
  contactsOut->GetCellData()->AddArray(strokeArray);
  contactsOut->GetFieldData()->AddArray(rejected);
  contactsOut->GetFieldData()->AddArray(rejectedRules);
  return 1;
}

void vtkContactGraphFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfRejectedStrokes: " << this->NumberOfRejectedStrokes << "\n";
}
