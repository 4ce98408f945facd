#include "vtkCutBlockScene.h"

#include "vtkClipRocksWithPlane.h"
#include "vtkExplodeRocks.h"
#include "vtkGeologicBlockScene.h"

#include "vtkActor.h"
#include "vtkCellData.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

#include <algorithm>

vtkStandardNewMacro(vtkCutBlockScene);

vtkCutBlockScene::vtkCutBlockScene()
  : Style(vtkSmartPointer<vtkGeologicBlockScene>::New())
  , Explode(vtkSmartPointer<vtkExplodeRocks>::New())
  , Clip(vtkSmartPointer<vtkClipRocksWithPlane>::New())
{
  this->Clip->SetInputConnection(this->Explode->GetOutputPort());
  this->Clip->ClippingOff();
}

vtkCutBlockScene::~vtkCutBlockScene() = default;

void vtkCutBlockScene::SetSolids(vtkMultiBlockDataSet* solids)
{
  this->Style->SetSolids(solids);
  this->Explode->SetInputData(solids);
  this->Modified();
}


void vtkCutBlockScene::SetView(int view)
{
  this->Style->SetView(view);
  this->Modified();
}

void vtkCutBlockScene::SetLegend(bool legend)
{
  this->Style->SetLegend(legend);
  this->Modified();
}

void vtkCutBlockScene::SetZScale(double scale)
{
  this->Explode->SetZScale(scale);
  this->Modified();
}

double vtkCutBlockScene::GetZScale()
{
  return this->Explode->GetZScale();
}

void vtkCutBlockScene::SetGap(double gap)
{
  this->Explode->SetGap(gap);
  this->Modified();
}

double vtkCutBlockScene::GetGap()
{
  return this->Explode->GetGap();
}

void vtkCutBlockScene::SetCutPlane(const double origin[3], const double normal[3])
{
  this->Clip->SetOrigin(origin[0], origin[1], origin[2]);
  this->Clip->SetNormal(normal[0], normal[1], normal[2]);
  this->Modified();
}

void vtkCutBlockScene::GetCutPlane(double origin[3], double normal[3])
{
  this->Clip->GetOrigin(origin);
  this->Clip->GetNormal(normal);
}

void vtkCutBlockScene::SetCutEnabled(bool enabled)
{
  this->Clip->SetClipping(enabled);
  this->Modified();
}

bool vtkCutBlockScene::GetCutEnabled()
{
  return this->Clip->GetClipping();
}

vtkMultiBlockDataSet* vtkCutBlockScene::GetRocks()
{
  this->Clip->Update();
  return this->Clip->GetOutput();
}

void vtkCutBlockScene::GetBounds(double bounds[6])
{
  this->Explode->Update();
  vtkMultiBlockDataSet* rocks = this->Explode->GetOutput();
  bounds[0] = bounds[2] = bounds[4] = 1e300;
  bounds[1] = bounds[3] = bounds[5] = -1e300;
  for (unsigned int b = 0; b < rocks->GetNumberOfBlocks(); ++b)
    if (auto* surface = vtkPolyData::SafeDownCast(rocks->GetBlock(b)))
      if (surface->GetNumberOfPoints() > 0)
      {
        double bb[6];
        surface->GetBounds(bb);
        for (int a = 0; a < 3; ++a)
        {
          bounds[2 * a] = std::min(bounds[2 * a], bb[2 * a]);
          bounds[2 * a + 1] = std::max(bounds[2 * a + 1], bb[2 * a + 1]);
        }
      }
}

void vtkCutBlockScene::Populate(vtkRenderer* renderer)
{
  if (!renderer || !this->Explode->GetNumberOfInputConnections(0))
  {
    vtkErrorMacro(<< "no renderer or no solids");
    return;
  }
  // One actor, one block per rock, each in its rock's colour: the cells'
  // `color` (every block carries its rock's, RockSolidBlocks.h, and the caps
  // of vtkClipRocksWithPlane take their rock's cell data), so the colours
  // follow the data through every cut, gap and z scale. Blocks from
  // elsewhere without it take the palette by block.
  vtkNew<vtkCompositePolyDataMapper2> mapper;
  mapper->SetInputConnection(this->Clip->GetOutputPort());
  this->Explode->Update();
  vtkMultiBlockDataSet* solids = this->Explode->GetOutput();
  bool colored = solids->GetNumberOfBlocks() > 0;
  for (unsigned int b = 0; b < solids->GetNumberOfBlocks(); ++b)
    if (auto* surface = vtkPolyData::SafeDownCast(solids->GetBlock(b)))
      colored = colored && surface->GetCellData()->GetArray("color") != nullptr;
  if (colored)
  {
    mapper->ScalarVisibilityOn();
    mapper->SetScalarModeToUseCellFieldData();
    mapper->SelectColorArray("color");
    mapper->SetColorModeToDirectScalars();
  }
  else
  {
    mapper->ScalarVisibilityOff();
    vtkNew<vtkCompositeDataDisplayAttributes> attributes;
    mapper->SetCompositeDataDisplayAttributes(attributes);
    for (unsigned int b = 0; b < solids->GetNumberOfBlocks(); ++b)
    {
      double rgb[3];
      this->Style->GetRockColor(b, rgb);
      mapper->SetBlockColor(b + 1, rgb); // flat index: 0 is the root
    }
  }
  this->Actor = vtkSmartPointer<vtkActor>::New();
  this->Actor->SetMapper(mapper);
  this->Actor->GetProperty()->SetAmbient(0.25);
  this->Actor->GetProperty()->SetDiffuse(0.8);
  // Neighbouring rocks share their contact (and their sections' edges):
  // each shows only its outside.
  this->Actor->GetProperty()->BackfaceCullingOn();
  renderer->AddActor(this->Actor);
  if (this->Style->GetLegend())
    this->Style->AddLegend(renderer);
  double bounds[6];
  this->GetBounds(bounds);
  this->Style->PlaceCamera(renderer, bounds);
}

vtkActor* vtkCutBlockScene::GetActor()
{
  return this->Actor;
}

void vtkCutBlockScene::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  double origin[3], normal[3];
  this->GetCutPlane(origin, normal);
  os << indent << "ZScale: " << this->GetZScale() << "\n";
  os << indent << "Gap: " << this->GetGap() << "\n";
  os << indent << "CutEnabled: " << (this->GetCutEnabled() ? "On" : "Off") << "\n";
  os << indent << "CutPlane: origin " << origin[0] << " " << origin[1] << " " << origin[2] << ", normal " << normal[0]
     << " " << normal[1] << " " << normal[2] << "\n";
}
