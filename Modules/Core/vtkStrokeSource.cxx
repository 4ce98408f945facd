#include "vtkStrokeSource.h"

#include "DocumentError.h"
#include "MapDocumentIO.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <limits>

vtkStandardNewMacro(vtkStrokeSource);

vtkStrokeSource::vtkStrokeSource()
{
  this->SetNumberOfInputPorts(0);
}

vtkStrokeSource::~vtkStrokeSource()
{
  this->SetFileName(nullptr);
}

int vtkStrokeSource::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->LastError.clear();
  if (!this->FileName || !*this->FileName)
  {
    this->LastError = "no FileName";
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  geosketch::MapDocument doc;
  try
  {
    doc = geosketch::readMapDocument(this->FileName);
  }
  catch (const geosketch::DocumentError& e)
  {
    this->LastError = e.what();
    vtkErrorMacro(<< this->LastError);
    return 0;
  }

  const double nan = std::numeric_limits<double>::quiet_NaN();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkStringArray> pen, rock, side;
  pen->SetName("Pen");
  rock->SetName("Rock");
  side->SetName("Side");
  vtkNew<vtkDoubleArray> zoom, time;
  zoom->SetName("Zoom");
  time->SetName("Time");
  vtkNew<vtkIntArray> order;
  order->SetName("Order");

  for (std::size_t i = 0; i < doc.strokes.size(); ++i)
  {
    const geosketch::Stroke& s = doc.strokes[i];
    lines->InsertNextCell(static_cast<vtkIdType>(s.points.size()));
    for (std::size_t k = 0; k < s.points.size(); ++k)
    {
      lines->InsertCellPoint(points->InsertNextPoint(s.points[k].x(), s.points[k].y(), doc.map.top));
      time->InsertNextValue(s.time.empty() ? nan : s.time[k]);
    }
    pen->InsertNextValue(geosketch::penName(s.pen));
    rock->InsertNextValue(s.rock ? *s.rock : std::string());
    side->InsertNextValue(geosketch::sideName(s.side));
    zoom->InsertNextValue(s.zoom ? *s.zoom : nan);
    order->InsertNextValue(static_cast<int>(i));
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetCellData()->AddArray(pen);
  output->GetCellData()->AddArray(rock);
  output->GetCellData()->AddArray(side);
  output->GetCellData()->AddArray(zoom);
  output->GetCellData()->AddArray(order);
  output->GetPointData()->AddArray(time);

  vtkNew<vtkDoubleArray> bounds;
  bounds->SetName("MapBounds");
  const geosketch::Box2& b = doc.map.bounds;
  for (double v : { b.xmin, b.ymin, b.xmax, b.ymax })
    bounds->InsertNextValue(v);
  vtkNew<vtkDoubleArray> top, bottom;
  top->SetName("MapTop");
  top->InsertNextValue(doc.map.top);
  bottom->SetName("MapBottom");
  bottom->InsertNextValue(doc.map.bottom);
  vtkNew<vtkStringArray> baseRock;
  baseRock->SetName("BaseRock");
  baseRock->InsertNextValue(doc.map.baseRock);
  // The legend: rock names with their colours and patterns ("" when absent).
  vtkNew<vtkStringArray> legendRocks, legendColors, legendPatterns;
  legendRocks->SetName("LegendRocks");
  legendColors->SetName("LegendColors");
  legendPatterns->SetName("LegendPatterns");
  for (const auto& r : doc.rocks)
  {
    legendRocks->InsertNextValue(r.name);
    legendColors->InsertNextValue(r.color ? *r.color : std::string());
    legendPatterns->InsertNextValue(r.pattern ? *r.pattern : std::string());
  }
  vtkFieldData* fd = output->GetFieldData();
  fd->AddArray(legendRocks);
  fd->AddArray(legendColors);
  fd->AddArray(legendPatterns);
  fd->AddArray(bounds);
  fd->AddArray(top);
  fd->AddArray(bottom);
  fd->AddArray(baseRock);
  return 1;
}

void vtkStrokeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
