#include "StrokePolyData.h"

#include "DocumentError.h"
#include "MapDocumentIO.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace geosketch
{
namespace
{
using nlohmann::json;

vtkSmartPointer<vtkStringArray> strings(const char* name)
{
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  return a.Get();
}

vtkSmartPointer<vtkDoubleArray> doubles(const char* name, int components = 1)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  return a.Get();
}

std::string stringAt(vtkAbstractArray* array, vtkIdType i)
{
  auto* s = vtkStringArray::SafeDownCast(array);
  return s && i < s->GetNumberOfValues() ? s->GetValue(i) : std::string();
}

/// The k-th value of a field array of one component (or the k-th component
/// of its one tuple).
double valueAt(vtkDataArray* a, vtkIdType k)
{
  return a->GetNumberOfComponents() > k && a->GetNumberOfTuples() == 1 ? a->GetComponent(0, static_cast<int>(k))
                                                                       : a->GetComponent(k, 0);
}
}

void mapDocumentToPolyData(const MapDocument& doc, vtkPolyData* output)
{
  output->Initialize();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  auto pen = strings("Pen"), rock = strings("Rock"), side = strings("Side");
  auto zoom = doubles("Zoom"), group = doubles("Group"), time = doubles("Time");
  vtkNew<vtkIntArray> order;
  order->SetName("Order");
  for (std::size_t i = 0; i < doc.strokes.size(); ++i)
  {
    const Stroke& s = doc.strokes[i];
    lines->InsertNextCell(static_cast<vtkIdType>(s.points.size()));
    for (std::size_t k = 0; k < s.points.size(); ++k)
    {
      lines->InsertCellPoint(points->InsertNextPoint(s.points[k].x(), s.points[k].y(), doc.map.top));
      time->InsertNextValue(s.time.empty() ? nan : s.time[k]);
    }
    pen->InsertNextValue(penName(s.pen));
    rock->InsertNextValue(s.rock ? *s.rock : std::string());
    side->InsertNextValue(sideName(s.side));
    zoom->InsertNextValue(s.zoom ? *s.zoom : nan);
    group->InsertNextValue(s.group ? static_cast<double>(*s.group) : nan);
    order->InsertNextValue(static_cast<int>(i));
  }
  output->SetPoints(points);
  output->SetLines(lines);
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ pen, rock, side, zoom, group, order })
    output->GetCellData()->AddArray(a);
  output->GetPointData()->AddArray(time);

  vtkFieldData* fd = output->GetFieldData();
  auto bounds = doubles("MapBounds");
  const Box2& b = doc.map.bounds;
  for (double v : { b.xmin, b.ymin, b.xmax, b.ymax })
    bounds->InsertNextValue(v);
  auto top = doubles("MapTop"), bottom = doubles("MapBottom");
  top->InsertNextValue(doc.map.top);
  bottom->InsertNextValue(doc.map.bottom);
  auto baseRock = strings("BaseRock");
  baseRock->InsertNextValue(doc.map.baseRock);
  // The legend: rock names with their colours, patterns and thicknesses.
  auto legendRocks = strings("LegendRocks"), legendColors = strings("LegendColors"), legendPatterns = strings("LegendPatterns");
  auto legendThicknesses = doubles("LegendThicknesses");
  for (const auto& r : doc.rocks)
  {
    legendRocks->InsertNextValue(r.name);
    legendColors->InsertNextValue(r.color ? *r.color : std::string());
    legendPatterns->InsertNextValue(r.pattern ? *r.pattern : std::string());
    legendThicknesses->InsertNextValue(r.thickness ? *r.thickness : nan);
  }
  auto structures = strings("Structures");
  for (const Structure& s : doc.structures)
    structures->InsertNextValue(structureJson(s).dump());
  auto column = strings("Column");
  for (const ColumnSeries& c : doc.column)
    column->InsertNextValue(columnSeriesJson(c).dump());
  auto contacts = doubles("ContactObservations", 3), orientations = doubles("OrientationObservations", 5);
  auto contactRocks = strings("ContactObservationRocks"), orientationRocks = strings("OrientationObservationRocks");
  for (const ContactObservation& o : doc.contactObservations)
  {
    contacts->InsertNextTuple3(o.position.x(), o.position.y(), o.position.z());
    contactRocks->InsertNextValue(o.rock);
  }
  for (const OrientationObservation& o : doc.orientationObservations)
  {
    const double t[5] = { o.position.x(), o.position.y(), o.position.z(), o.dip, o.dipDirection };
    orientations->InsertNextTuple(t);
    orientationRocks->InsertNextValue(o.rock);
  }
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ legendRocks, legendColors, legendPatterns,
         legendThicknesses, bounds, top, bottom, baseRock, structures, column, contacts, contactRocks, orientations,
         orientationRocks })
    fd->AddArray(a);
}

MapDocument mapDocumentFromPolyData(vtkPolyData* input, const std::string& name)
{
  if (!input)
    throw DocumentError(name, "", "no strokes: the input is not polydata");
  vtkFieldData* fd = input->GetFieldData();
  vtkDataArray* bounds = fd->GetArray("MapBounds");
  if (!bounds || bounds->GetNumberOfTuples() * bounds->GetNumberOfComponents() < 4)
    throw DocumentError(name, "", "the strokes have no MapBounds field data (use vtkStrokeSource)");
  vtkDataArray* bottom = fd->GetArray("MapBottom");
  if (!bottom || bottom->GetNumberOfTuples() * bottom->GetNumberOfComponents() < 1)
    throw DocumentError(name, "", "the strokes have no MapBottom field data (use vtkStrokeSource)");
  vtkCellData* cd = input->GetCellData();
  vtkAbstractArray* pens = cd->GetAbstractArray("Pen");
  if (!pens && input->GetNumberOfCells() > 0)
    throw DocumentError(name, "", "the strokes have no Pen cell data (use vtkStrokeSource)");

  json root;
  root["format"] = "geosketch-map/1";
  json map = { { "bounds", { valueAt(bounds, 0), valueAt(bounds, 1), valueAt(bounds, 2), valueAt(bounds, 3) } },
    { "bottom", valueAt(bottom, 0) } };
  if (vtkDataArray* top = fd->GetArray("MapTop"))
    if (top->GetNumberOfTuples() > 0)
      map["top"] = top->GetComponent(0, 0);
  if (auto* base = vtkStringArray::SafeDownCast(fd->GetAbstractArray("BaseRock")))
    if (base->GetNumberOfValues() > 0)
      map["base_rock"] = base->GetValue(0);
  root["map"] = map;

  // The legend.
  if (auto* rocks = vtkStringArray::SafeDownCast(fd->GetAbstractArray("LegendRocks")))
  {
    json legend = json::array();
    vtkAbstractArray* colors = fd->GetAbstractArray("LegendColors");
    vtkAbstractArray* patterns = fd->GetAbstractArray("LegendPatterns");
    vtkDataArray* thicknesses = fd->GetArray("LegendThicknesses");
    for (vtkIdType r = 0; r < rocks->GetNumberOfValues(); ++r)
    {
      json rock = { { "name", rocks->GetValue(r) } };
      if (const std::string c = stringAt(colors, r); !c.empty())
        rock["color"] = c;
      if (const std::string p = stringAt(patterns, r); !p.empty())
        rock["pattern"] = p;
      if (thicknesses && r < thicknesses->GetNumberOfTuples() && std::isfinite(thicknesses->GetComponent(r, 0)))
        rock["thickness"] = thicknesses->GetComponent(r, 0);
      legend.push_back(rock);
    }
    root["rocks"] = legend;
  }

  // The strokes, in drawing order: the polylines (read from the lines'
  // cell array itself, so that cells appended to it count without the
  // polydata's cell links built again; cell data follow the vertices, none
  // in stroke polydata).
  vtkCellArray* lines = input->GetLines();
  const vtkIdType n = lines ? lines->GetNumberOfCells() : 0;
  const vtkIdType firstLine = input->GetVerts() ? input->GetVerts()->GetNumberOfCells() : 0;
  vtkAbstractArray* rockNames = cd->GetAbstractArray("Rock");
  vtkAbstractArray* sides = cd->GetAbstractArray("Side");
  vtkDataArray* zooms = cd->GetArray("Zoom");
  vtkDataArray* groups = cd->GetArray("Group");
  vtkDataArray* orders = cd->GetArray("Order");
  vtkDataArray* times = input->GetPointData()->GetArray("Time");
  auto at = [](vtkAbstractArray* a, vtkIdType c) { return a && c < a->GetNumberOfTuples(); };
  std::vector<vtkIdType> cells(static_cast<std::size_t>(n));
  std::iota(cells.begin(), cells.end(), 0);
  if (orders)
    std::stable_sort(cells.begin(), cells.end(),
      [&](vtkIdType a, vtkIdType b)
      {
        const double oa = at(orders, firstLine + a) ? orders->GetComponent(firstLine + a, 0) : double(a);
        const double ob = at(orders, firstLine + b) ? orders->GetComponent(firstLine + b, 0) : double(b);
        return oa < ob;
      });
  json strokes = json::array();
  vtkNew<vtkIdList> ids;
  for (vtkIdType line : cells)
  {
    const vtkIdType c = firstLine + line;
    json stroke = { { "pen", stringAt(pens, c) } };
    lines->GetCellAtId(line, ids);
    json points = json::array(), time = json::array();
    bool timed = times != nullptr && ids->GetNumberOfIds() > 0;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double p[3];
      input->GetPoint(ids->GetId(k), p);
      points.push_back({ p[0], p[1] });
      if (timed)
      {
        const double t = times->GetComponent(ids->GetId(k), 0);
        timed = std::isfinite(t);
        time.push_back(t);
      }
    }
    stroke["points"] = points;
    if (timed)
      stroke["time"] = time;
    if (at(zooms, c) && std::isfinite(zooms->GetComponent(c, 0)))
      stroke["zoom"] = zooms->GetComponent(c, 0);
    if (at(groups, c) && std::isfinite(groups->GetComponent(c, 0)))
      stroke["group"] = static_cast<long long>(groups->GetComponent(c, 0));
    if (stroke["pen"] == "contact")
    {
      if (const std::string r = stringAt(rockNames, c); !r.empty())
        stroke["rock"] = r;
      if (const std::string side = stringAt(sides, c); !side.empty())
        stroke["side"] = side;
    }
    strokes.push_back(stroke);
  }
  root["strokes"] = strokes;

  // Structures and the column: one JSON object each.
  auto objects = [&](const char* arrayName, const char* key)
  {
    auto* a = vtkStringArray::SafeDownCast(fd->GetAbstractArray(arrayName));
    if (!a)
      return;
    json list = json::array();
    for (vtkIdType k = 0; k < a->GetNumberOfValues(); ++k)
    {
      json value = json::parse(a->GetValue(k), nullptr, false);
      if (value.is_discarded())
        throw DocumentError(name, "", std::string("field data ") + arrayName + " value " + std::to_string(k) +
            " is not JSON: \"" + a->GetValue(k) + "\"");
      list.push_back(std::move(value));
    }
    root[key] = list;
  };
  objects("Structures", "structures");
  objects("Column", "column");

  // Field data.
  vtkDataArray* contacts = fd->GetArray("ContactObservations");
  vtkDataArray* orientations = fd->GetArray("OrientationObservations");
  if (contacts || orientations)
  {
    json observations = { { "contacts", json::array() }, { "orientations", json::array() } };
    if (contacts)
    {
      vtkAbstractArray* rocks = fd->GetAbstractArray("ContactObservationRocks");
      if (contacts->GetNumberOfComponents() != 3)
        throw DocumentError(name, "", "field data ContactObservations needs 3 components (x, y, z)");
      for (vtkIdType k = 0; k < contacts->GetNumberOfTuples(); ++k)
      {
        const double* t = contacts->GetTuple3(k);
        observations["contacts"].push_back({ t[0], t[1], t[2], stringAt(rocks, k) });
      }
    }
    if (orientations)
    {
      vtkAbstractArray* rocks = fd->GetAbstractArray("OrientationObservationRocks");
      if (orientations->GetNumberOfComponents() != 5)
        throw DocumentError(name, "", "field data OrientationObservations needs 5 components (x, y, z, dip, dip direction)");
      for (vtkIdType k = 0; k < orientations->GetNumberOfTuples(); ++k)
      {
        double t[5];
        orientations->GetTuple(k, t);
        observations["orientations"].push_back({ t[0], t[1], t[2], t[3], t[4], stringAt(rocks, k) });
      }
    }
    root["observations"] = observations;
  }
  return parseMapDocumentJson(root, name);
}
}
