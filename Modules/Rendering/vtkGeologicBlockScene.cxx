#include "vtkGeologicBlockScene.h"

#include "RockColors.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkActor2D.h"
#include "vtkCellArray.h"
#include "vtkCoordinate.h"
#include "vtkPolyDataMapper2D.h"
#include "vtkProperty2D.h"
#include "vtkTextActor.h"
#include "vtkLight.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkTextProperty.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <algorithm>
#include <cmath>
#include <map>

vtkStandardNewMacro(vtkGeologicBlockScene);

vtkGeologicBlockScene::vtkGeologicBlockScene() = default;
vtkGeologicBlockScene::~vtkGeologicBlockScene() = default;

void vtkGeologicBlockScene::SetSolids(vtkMultiBlockDataSet* solids)
{
  this->Solids = solids;
  this->Modified();
}

std::vector<vtkGeologicBlockScene::Rock> vtkGeologicBlockScene::Rocks()
{
  std::vector<Rock> rocks;
  if (!this->Solids)
    return rocks;
  for (unsigned int b = 0; b < this->Solids->GetNumberOfBlocks(); ++b)
  {
    auto* surface = vtkPolyData::SafeDownCast(this->Solids->GetBlock(b));
    if (!surface || surface->GetNumberOfCells() == 0)
      continue;
    const char* name = this->Solids->HasMetaData(b) ? this->Solids->GetMetaData(b)->Get(vtkCompositeDataSet::NAME()) : nullptr;
    Rock r;
    r.block = b;
    r.name = name ? name : "rock " + std::to_string(b);
    vtkDataArray* series = surface->GetCellData()->GetArray("series");
    r.series = series ? static_cast<int>(series->GetTuple1(0)) : 0;
    vtkDataArray* rank = surface->GetFieldData()->GetArray("AgeRank");
    r.ageRank = rank && rank->GetNumberOfTuples() > 0 ? static_cast<int>(rank->GetTuple1(0)) : static_cast<int>(b);
    // The rock's colour, as the model's legend decided it (RockSolidBlocks.h);
    // blocks without one (a file from elsewhere) take the palette.
    vtkDataArray* color = surface->GetFieldData()->GetArray("Color");
    if (color && color->GetNumberOfComponents() == 3 && color->GetNumberOfTuples() > 0)
      color->GetTuple(0, r.color);
    else
    {
      const geosketch::Rgb c = geosketch::rockColor(geosketch::MapDocument(), r.name, static_cast<int>(b));
      std::copy(c.begin(), c.end(), r.color);
    }
    rocks.push_back(r);
  }
  return rocks;
}

void vtkGeologicBlockScene::GetRockColor(unsigned int block, double rgb[3])
{
  for (const Rock& r : this->Rocks())
    if (r.block == block)
    {
      std::copy(r.color, r.color + 3, rgb);
      return;
    }
  rgb[0] = rgb[1] = rgb[2] = 0.5;
}

void vtkGeologicBlockScene::Populate(vtkRenderer* renderer)
{
  if (!renderer || !this->Solids)
  {
    vtkErrorMacro(<< "no renderer or no solids");
    return;
  }
  renderer->SetBackground(1, 1, 1);
  const std::vector<Rock> rocks = this->Rocks();
  double bounds[6] = { 1e300, -1e300, 1e300, -1e300, 1e300, -1e300 };
  vtkNew<vtkTransform> scale;
  scale->Scale(1, 1, this->ZScale);
  for (const Rock& r : rocks)
  {
    vtkNew<vtkTransformPolyDataFilter> transform;
    transform->SetInputData(vtkPolyData::SafeDownCast(this->Solids->GetBlock(r.block)));
    transform->SetTransform(scale);
    transform->Update();
    double bb[6];
    transform->GetOutput()->GetBounds(bb);
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = std::min(bounds[2 * a], bb[2 * a]);
      bounds[2 * a + 1] = std::max(bounds[2 * a + 1], bb[2 * a + 1]);
    }
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(transform->GetOutputPort());
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(r.color[0], r.color[1], r.color[2]);
    actor->GetProperty()->SetAmbient(0.25);
    actor->GetProperty()->SetDiffuse(0.8);
    // Neighbouring rocks share their contact: each shows only its outside.
    actor->GetProperty()->BackfaceCullingOn();
    renderer->AddActor(actor);
  }
  if (rocks.empty())
    return;
  if (this->Legend)
    this->AddLegend(renderer);
  this->PlaceCamera(renderer, bounds);
}

void vtkGeologicBlockScene::AddLegend(vtkRenderer* renderer)
{
  const std::vector<Rock> rocks = this->Rocks();
  if (!renderer || rocks.empty())
    return;
  // Youngest at the top (the age order of the whole model), a gap between
  // series. A colour swatch and the name in dark text.
  std::vector<Rock> order(rocks.rbegin(), rocks.rend());
  std::stable_sort(order.begin(), order.end(), [](const Rock& a, const Rock& b) { return a.ageRank > b.ageRank; });
  const double top = 0.95, step = 0.045, size = 0.03;
  // The legend's left edge: at 0.8 of the width, or further left for long
  // names, so that the longest ends inside the picture (14-pixel text is
  // about 8.4 pixels a character: 0.007 of a picture 1200 pixels wide).
  std::size_t longest = 0;
  for (const auto& e : order)
    longest = std::max(longest, e.name.size());
  const double x0 = std::max(0.45, std::min(0.80, 0.98 - size - 0.007 * static_cast<double>(longest)));
  int previousSeries = order.front().series;
  double y = top;
  for (const auto& e : order)
  {
    if (e.series != previousSeries)
    {
      y -= 0.5 * step; // a gap between series
      previousSeries = e.series;
    }
    vtkNew<vtkPoints> corners;
    corners->InsertNextPoint(x0, y - size, 0);
    corners->InsertNextPoint(x0 + size * 0.8, y - size, 0);
    corners->InsertNextPoint(x0 + size * 0.8, y, 0);
    corners->InsertNextPoint(x0, y, 0);
    vtkNew<vtkCellArray> square;
    const vtkIdType ids[4] = { 0, 1, 2, 3 };
    square->InsertNextCell(4, ids);
    vtkNew<vtkPolyData> swatch;
    swatch->SetPoints(corners);
    swatch->SetPolys(square);
    vtkNew<vtkCoordinate> normalized;
    normalized->SetCoordinateSystemToNormalizedViewport();
    vtkNew<vtkPolyDataMapper2D> mapper;
    mapper->SetInputData(swatch);
    mapper->SetTransformCoordinate(normalized);
    vtkNew<vtkActor2D> box;
    box->SetMapper(mapper);
    box->GetProperty()->SetColor(e.color[0], e.color[1], e.color[2]);
    renderer->AddViewProp(box);
    vtkNew<vtkTextActor> text;
    text->SetInput(e.name.c_str());
    text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    text->GetPositionCoordinate()->SetValue(x0 + size, y - size);
    text->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
    text->GetTextProperty()->SetFontSize(14);
    renderer->AddViewProp(text);
    y -= step;
  }
}

void vtkGeologicBlockScene::PlaceCamera(vtkRenderer* renderer, const double bounds[6])
{
  renderer->SetBackground(1, 1, 1);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]) };
  double direction[3] = { -1.0, -1.4, 1.1 }; // iso: from the south-west, above
  double up[3] = { 0, 0, 1 };
  switch (this->View)
  {
    case Top: direction[0] = 0, direction[1] = 0, direction[2] = 1, up[0] = 0, up[1] = 1, up[2] = 0; break;
    case North: direction[0] = 0, direction[1] = 1, direction[2] = 0; break;
    case South: direction[0] = 0, direction[1] = -1, direction[2] = 0; break;
    case East: direction[0] = 1, direction[1] = 0, direction[2] = 0; break;
    case West: direction[0] = -1, direction[1] = 0, direction[2] = 0; break;
    default: break;
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] + direction[0], centre[1] + direction[1], centre[2] + direction[2]);
  camera->SetViewUp(up);
  double box[6];
  std::copy(bounds, bounds + 6, box);
  renderer->ResetCamera(box);
  camera->Zoom(this->Legend ? 1.0 : 1.2);
  renderer->ResetCameraClippingRange();
}

void vtkGeologicBlockScene::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ZScale: " << this->ZScale << "\n";
  os << indent << "View: " << this->View << "\n";
  os << indent << "Legend: " << (this->Legend ? "On" : "Off") << "\n";
}
