// The map pipeline by ports, as the tests build it: strokes
// (vtkStrokeSource) -> contacts graph (vtkContactGraphFilter) -> geologic
// model on a grid (vtkGeologicModelFilter) -> rock solids (vtkSeriesCSG).
#pragma once

#include "vtkContactGraphFilter.h"
#include "vtkGeologicModelFilter.h"
#include "vtkNew.h"
#include "vtkSeriesCSG.h"
#include "vtkStrokeSource.h"

#include <string>

struct MapPipeline
{
  vtkNew<vtkStrokeSource> strokes;
  vtkNew<vtkContactGraphFilter> contacts;
  vtkNew<vtkGeologicModelFilter> model;
  vtkNew<vtkSeriesCSG> solids;

  /// A map document's text rather than its file.
  struct Text
  {
    std::string document;
  };

  MapPipeline(const std::string& map, int nx, int ny, int nz)
  {
    strokes->SetFileName(map.c_str());
    connect(nx, ny, nz);
  }
  MapPipeline(const Text& map, int nx, int ny, int nz)
  {
    strokes->SetDocumentText(map.document.c_str());
    connect(nx, ny, nz);
  }

private:
  void connect(int nx, int ny, int nz)
  {
    contacts->SetInputConnection(strokes->GetOutputPort());
    model->SetInputConnection(contacts->GetOutputPort(0));
    model->SetResolution(nx, ny, nz);
    solids->SetInputConnection(model->GetOutputPort());
  }
};
