/**
 * @class   vtkContactGraphFilter
 * @brief   the contacts graph of a sketched map: regions, contacts, series
 *
 * Input: strokes as produced by vtkStrokeSource (or read back from its .vtp):
 * polylines with cell data `Pen`, `Rock`, `Side`, `Zoom`, `Order` and field
 * data `MapBounds`, `MapTop`, `BaseRock`. The `contact` strokes are inserted
 * in `Order` into the contacts graph, with the processing and the geologic
 * rules of map-sketch.md (super-sampling, reverse Chaikin, trimming, rules).
 *
 * Output port 0: the regions of the map, triangulated (holes respected), at
 * the map's elevation, with cell data `rock` (string), `series` (int) and
 * `region` (int). Output port 1: the accepted contacts as polylines with
 * cell data `unconformity` (0 or 1) and `stroke` (the stroke's Order).
 * Field data `RejectedStrokes` (int) and `RejectedRules` (string) on port 1
 * list the strokes the rules rejected.
 */
#ifndef vtkContactGraphFilter_h
#define vtkContactGraphFilter_h

#include "GeoSketchInterpretationModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class GEOSKETCHINTERPRETATION_EXPORT vtkContactGraphFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkContactGraphFilter* New();
  vtkTypeMacro(vtkContactGraphFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The regions (port 0) and the contacts (port 1).
   */
  vtkPolyData* GetRegionsOutput() { return this->GetOutput(0); }
  vtkPolyData* GetContactsOutput() { return this->GetOutput(1); }

  /**
   * Number of contact strokes the geologic rules rejected in the last update.
   */
  vtkGetMacro(NumberOfRejectedStrokes, int);

protected:
  vtkContactGraphFilter();
  ~vtkContactGraphFilter() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfRejectedStrokes = 0;

private:
  vtkContactGraphFilter(const vtkContactGraphFilter&) = delete;
  void operator=(const vtkContactGraphFilter&) = delete;
};

#endif
