#include "vtkContactGraphFilter.h"

#include "ContactGraph.h"
#include "MapInterpretation.h"
#include "MapInterpreter.h"
#include "StrokePolyData.h"
#include "vtkMapInterpretation.h"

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

struct vtkContactGraphFilter::Internals
{
  geosketch::MapInterpreter Interpreter;
};

vtkContactGraphFilter::vtkContactGraphFilter()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
}


vtkContactGraphFilter::~vtkContactGraphFilter() = default;

int vtkContactGraphFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* regionsOut = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* contactsOut = vtkPolyData::GetData(outputVector, 1);
  this->NumberOfRejectedStrokes = 0;
  this->NumberOfContactsInserted = this->NumberOfContactsKept = 0;
  this->LastError.clear();
  vtkMapInterpretation::SetOn(regionsOut, nullptr);
  vtkMapInterpretation::SetOn(contactsOut, nullptr);
  this->Interpretation = nullptr;
  vtkNew<vtkMapInterpretation> carried;
  try
  {
    carried->Document = std::make_shared<const geosketch::MapDocument>(geosketch::mapDocumentFromPolyData(input, "strokes"));
    carried->Interpretation =
      std::make_shared<const geosketch::MapInterpretation>(this->Internal->Interpreter.interpret(*carried->Document));
  }
  catch (const std::exception& e)
  {
    this->LastError = e.what();
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  this->NumberOfContactsInserted = static_cast<int>(this->Internal->Interpreter.lastInterpretation().contactsInserted);
  this->NumberOfContactsKept = static_cast<int>(this->Internal->Interpreter.lastInterpretation().contactsKept);
  const geosketch::MapDocument& document = *carried->Document;
  const geosketch::MapInterpretation& interpretation = *carried->Interpretation;
  const geosketch::ContactGraph& graph = *interpretation.graph;
  const double top = document.map.top;

  vtkNew<vtkIntArray> rejected;
  rejected->SetName("RejectedStrokes");
  vtkNew<vtkStringArray> rejectedRules;
  rejectedRules->SetName("RejectedRules");
  for (const auto& outcome : interpretation.strokes)
    if (!outcome.accepted)
    {
      ++this->NumberOfRejectedStrokes;
      rejected->InsertNextValue(outcome.index);
      rejectedRules->InsertNextValue(outcome.rule);
      vtkWarningMacro(<< "stroke " << outcome.index << " rejected (" << outcome.rule << "): " << outcome.message);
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
    strokeArray->InsertNextValue(contact.stroke);
  }
  contactsOut->SetPoints(contactPoints);
  contactsOut->SetLines(lines);
  contactsOut->GetCellData()->AddArray(unconformity);
  contactsOut->GetCellData()->AddArray(strokeArray);
  contactsOut->GetFieldData()->AddArray(rejected);
  contactsOut->GetFieldData()->AddArray(rejectedRules);
  vtkMapInterpretation::SetOn(regionsOut, carried);
  vtkMapInterpretation::SetOn(contactsOut, carried);
  this->Interpretation = carried.Get();
  return 1;
}

vtkMapInterpretation* vtkContactGraphFilter::GetInterpretation()
{
  return this->Interpretation;
}

void vtkContactGraphFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfRejectedStrokes: " << this->NumberOfRejectedStrokes << "\n";
}
