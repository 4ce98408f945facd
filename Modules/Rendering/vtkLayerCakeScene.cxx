#include "vtkLayerCakeScene.h"

#include "vtkLithologyPatternSource.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkDataArray.h"
#include "vtkFeatureEdges.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkTexture.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>

vtkStandardNewMacro(vtkLayerCakeScene);

vtkLayerCakeScene::vtkLayerCakeScene() = default;
vtkLayerCakeScene::~vtkLayerCakeScene() = default;

void vtkLayerCakeScene::SetModel(vtkMultiBlockDataSet* model)
{
  this->Model = model;
  this->Modified();
}

void vtkLayerCakeScene::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "View: " << (this->View == Front ? "front" : "iso") << "\n";
  os << indent << "PatternSize: " << this->PatternSize << "\n";
  os << indent << "Outlines: " << this->Outlines << "\n";
  os << indent << "HeightColors: " << this->HeightColors << "\n";
  os << indent << "Mipmaps: " << this->Mipmaps << "\n";
}

namespace
{
std::array<double, 3> fieldTuple(vtkPolyData* poly, const char* name, std::array<double, 3> fallback)
{
  vtkDataArray* a = poly->GetFieldData()->GetArray(name);
  if (!a || a->GetNumberOfTuples() < 1)
    return fallback;
  for (int k = 0; k < std::min(3, a->GetNumberOfComponents()); ++k)
    fallback[k] = a->GetComponent(0, k);
  return fallback;
}

/// The polygons of `poly` that `keep` selects, on the same points (and
/// point data), with their cell data.
template <typename Keep>
vtkSmartPointer<vtkPolyData> cellsWhere(vtkPolyData* poly, Keep keep)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(poly->GetPoints());
  out->GetPointData()->ShallowCopy(poly->GetPointData());
  vtkNew<vtkCellArray> polys;
  out->GetCellData()->CopyAllocate(poly->GetCellData());
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < poly->GetNumberOfCells(); ++c)
    if (keep(c))
    {
      poly->GetCellPoints(c, ids);
      const vtkIdType n = polys->InsertNextCell(ids);
      out->GetCellData()->CopyData(poly->GetCellData(), c, n);
    }
  out->SetPolys(polys);
  return out;
}

/// A terrain ramp: low green, middle tan, high white-brown.
std::array<double, 3> heightColor(double t)
{
  const std::array<std::array<double, 3>, 4> stops{ { { 0.33, 0.55, 0.30 }, { 0.65, 0.72, 0.42 },
    { 0.72, 0.58, 0.40 }, { 0.93, 0.90, 0.86 } } };
  t = std::clamp(t, 0.0, 1.0) * 3.0;
  const int i = std::min(2, static_cast<int>(t));
  const double f = t - i;
  return { stops[i][0] + f * (stops[i + 1][0] - stops[i][0]), stops[i][1] + f * (stops[i + 1][1] - stops[i][1]),
    stops[i][2] + f * (stops[i + 1][2] - stops[i][2]) };
}
}

void vtkLayerCakeScene::Populate(vtkRenderer* renderer)
{
  vtkMultiBlockDataSet* layers =
    this->Model ? vtkMultiBlockDataSet::SafeDownCast(this->Model->GetBlock(0)) : nullptr;
  if (!renderer || !layers)
  {
    vtkErrorMacro(<< "no renderer or no layer-cake model");
    return;
  }
  renderer->SetBackground(1, 1, 1);
  double bounds[6] = { 1e300, -1e300, 1e300, -1e300, 1e300, -1e300 };
  bool translucent = false;
  for (unsigned int b = 0; b < layers->GetNumberOfBlocks(); ++b)
  {
    vtkPolyData* poly = vtkPolyData::SafeDownCast(layers->GetBlock(b));
    if (!poly || poly->GetNumberOfCells() == 0)
      continue;
    double bb[6];
    poly->GetBounds(bb);
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = std::min(bounds[2 * a], bb[2 * a]);
      bounds[2 * a + 1] = std::max(bounds[2 * a + 1], bb[2 * a + 1]);
    }
  }
  const double height = bounds[3];
  for (unsigned int b = 0; b < layers->GetNumberOfBlocks(); ++b)
  {
    vtkPolyData* poly = vtkPolyData::SafeDownCast(layers->GetBlock(b));
    if (!poly || poly->GetNumberOfCells() == 0)
      continue;
    const std::array<double, 3> color = fieldTuple(poly, "Color", { 0.7, 0.7, 0.7 });
    const double opacity = fieldTuple(poly, "Opacity", { 1.0, 0, 0 })[0];
    auto* patterns = vtkStringArray::SafeDownCast(poly->GetFieldData()->GetAbstractArray("Pattern"));
    const std::string pattern = patterns && patterns->GetNumberOfValues() ? patterns->GetValue(0) : "";

    translucent = translucent || opacity < 1.0;
    auto addActor = [&](vtkPolyData* part, vtkTexture* texture) {
      vtkNew<vtkPolyDataMapper> mapper;
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetOpacity(opacity);
      // Lit softly, as a printed illustration: the top keeps its pattern readable.
      actor->GetProperty()->SetAmbient(0.45);
      actor->GetProperty()->SetDiffuse(0.6);
      mapper->SetInputData(part);
      if (texture)
      {
        mapper->ScalarVisibilityOff();
        actor->SetTexture(texture);
        actor->GetProperty()->SetColor(1, 1, 1);
      }
      else
      {
        mapper->SetScalarModeToUseCellData();
        mapper->SetColorModeToDirectScalars();
        mapper->ScalarVisibilityOn();
      }
      renderer->AddActor(actor);
    };
    vtkDataArray* face = poly->GetCellData()->GetArray("Face");
    auto upward = [&](vtkIdType c) {
      const int kind = face ? static_cast<int>(face->GetTuple1(c)) : 0;
      return kind == 3 || kind == 4;
    };
    if (!pattern.empty())
    {
      vtkNew<vtkLithologyPatternSource> tile;
      tile->SetPattern(pattern.c_str());
      tile->SetColor(color[0], color[1], color[2]);
      tile->SetSize(this->PatternSize);
      vtkNew<vtkTexture> texture;
      texture->SetInputConnection(tile->GetOutputPort());
      texture->RepeatOn();
      texture->InterpolateOn();
      texture->SetMipmap(this->Mipmaps);
      addActor(this->HeightColors ? cellsWhere(poly, [&](vtkIdType c) { return !upward(c); }).GetPointer() : poly,
        texture);
    }
    if (pattern.empty() || this->HeightColors)
    {
      // The layer's colour, its upward faces by height.
      vtkSmartPointer<vtkPolyData> plain = pattern.empty() ? vtkSmartPointer<vtkPolyData>(poly)
                                                           : cellsWhere(poly, upward);
      vtkNew<vtkPolyData> coloured;
      coloured->ShallowCopy(plain);
      vtkDataArray* kinds = plain->GetCellData()->GetArray("Face");
      vtkDataArray* elevation = plain->GetPointData()->GetArray("Elevation");
      vtkNew<vtkUnsignedCharArray> rgb;
      rgb->SetName("Colors");
      rgb->SetNumberOfComponents(3);
      rgb->SetNumberOfTuples(plain->GetNumberOfCells());
      vtkNew<vtkIdList> ids;
      for (vtkIdType c = 0; c < plain->GetNumberOfCells(); ++c)
      {
        std::array<double, 3> rgbc = color;
        const int kind = kinds ? static_cast<int>(kinds->GetTuple1(c)) : 0;
        if (elevation && (kind == 3 || kind == 4) && height > 0)
        {
          plain->GetCellPoints(c, ids);
          double y = 0;
          for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
            y += elevation->GetTuple1(ids->GetId(k));
          rgbc = heightColor(y / ids->GetNumberOfIds() / height);
        }
        for (int k = 0; k < 3; ++k)
          rgb->SetComponent(c, k, std::round(255 * std::clamp(rgbc[k], 0.0, 1.0)));
      }
      coloured->GetCellData()->SetScalars(rgb);
      addActor(coloured, nullptr);
    }

    if (this->Outlines)
    {
      vtkNew<vtkCleanPolyData> merge;
      merge->SetInputData(poly);
      merge->PointMergingOn();
      merge->SetTolerance(0.0);
      vtkNew<vtkFeatureEdges> edges;
      edges->SetInputConnection(merge->GetOutputPort());
      edges->BoundaryEdgesOn();
      edges->FeatureEdgesOn();
      edges->SetFeatureAngle(40);
      edges->NonManifoldEdgesOff();
      edges->ManifoldEdgesOff();
      edges->ColoringOff();
      vtkNew<vtkPolyDataMapper> edgeMapper;
      edgeMapper->SetInputConnection(edges->GetOutputPort());
      edgeMapper->ScalarVisibilityOff();
      edgeMapper->SetResolveCoincidentTopologyToPolygonOffset();
      vtkNew<vtkActor> edgeActor;
      edgeActor->SetMapper(edgeMapper);
      edgeActor->GetProperty()->SetColor(0.12, 0.12, 0.12);
      edgeActor->GetProperty()->SetLineWidth(1.5);
      edgeActor->GetProperty()->SetOpacity(opacity);
      edgeActor->GetProperty()->LightingOff();
      renderer->AddActor(edgeActor);
    }
  }
  if (auto* drawings = vtkMultiBlockDataSet::SafeDownCast(this->Model->GetBlock(1)))
    for (unsigned int d = 0; d < drawings->GetNumberOfBlocks(); ++d)
    {
      vtkPolyData* line = vtkPolyData::SafeDownCast(drawings->GetBlock(d));
      if (!line)
        continue;
      const std::array<double, 3> color = fieldTuple(line, "Color", { 0, 0, 0 });
      const double width = fieldTuple(line, "Width", { 1, 0, 0 })[0];
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputData(line);
      mapper->ScalarVisibilityOff();
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(color[0], color[1], color[2]);
      actor->GetProperty()->SetLineWidth(static_cast<float>(width));
      actor->GetProperty()->RenderLinesAsTubesOn();
      actor->GetProperty()->LightingOff();
      renderer->AddActor(actor);
    }
  if (auto* faults = vtkPolyData::SafeDownCast(this->Model->GetBlock(2)))
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(faults);
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.75, 0.08, 0.08);
    actor->GetProperty()->SetLineWidth(2.5);
    actor->GetProperty()->LightingOff();
    renderer->AddActor(actor);
  }
  if (translucent)
  {
    renderer->UseDepthPeelingOn();
    renderer->SetMaximumNumberOfPeels(8);
  }

  // The camera: the sketched face (z = max) seen from in front, or from the front, right and above.
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  double direction[3] = { 0.0, 0.0, 1.0 };
  if (this->View == Iso)
  {
    direction[0] = 0.75;
    direction[1] = 0.6;
    direction[2] = 1.0;
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] + direction[0], centre[1] + direction[1], centre[2] + direction[2]);
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCamera(bounds);
  if (this->View == Front)
  {
    // The section fills the picture, as drawn: a parallel projection.
    double aspect = 4.0 / 3.0;
    if (vtkRenderWindow* window = renderer->GetRenderWindow())
    {
      const int* size = window->GetSize();
      if (size[0] > 0 && size[1] > 0)
        aspect = static_cast<double>(size[0]) / size[1];
    }
    camera->ParallelProjectionOn();
    camera->SetParallelScale(
      1.06 * std::max(0.5 * (bounds[3] - bounds[2]), 0.5 * (bounds[1] - bounds[0]) / aspect));
  }
  else
    camera->Zoom(1.25);
  renderer->ResetCameraClippingRange();
}
