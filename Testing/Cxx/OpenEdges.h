// The number of edges of a surface that are not shared by exactly two of its
// polygons (boundary and non-manifold edges, vtkFeatureEdges): 0 for a
// closed 2-manifold surface.
#pragma once

#include "vtkFeatureEdges.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

inline vtkIdType openEdges(vtkPolyData* surface)
{
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(surface);
  edges->BoundaryEdgesOn();
  edges->NonManifoldEdgesOn();
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  edges->Update();
  return edges->GetOutput()->GetNumberOfCells();
}
