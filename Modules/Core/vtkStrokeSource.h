/**
 * @class   vtkStrokeSource
 * @brief   the strokes of a geosketch-map/1 document as polylines
 *
 * vtkStrokeSource reads a map sketch document (FileName) and produces one
 * polyline cell per stroke, in drawing order, at the elevation of the map
 * surface (`map.top`). Cell data: `Pen` (string: contact, symbol, base,
 * angle, cut), `Rock` (string, empty when the stroke names none), `Side`
 * (string: left, right or empty), `Zoom` (double, NaN when absent) and
 * `Order` (int, the stroke's index in the document). Point data: `Time`
 * (seconds, NaN when the stroke has no times). Field data describe the map:
 * `MapBounds` (xmin, ymin, xmax, ymax), `MapTop`, `MapBottom` and `BaseRock`,
 * and the legend: `LegendRocks`, `LegendColors` ("#rrggbb" or "") and
 * `LegendPatterns` (a lithology name or ""), one value per legend entry.
 * The output can be written to .vtp and read back; vtkContactGraphFilter
 * takes either.
 *
 * A document that breaks the specification makes the request fail with an
 * error naming the file and the JSON pointer (see GetLastError()).
 */
#ifndef vtkStrokeSource_h
#define vtkStrokeSource_h

#include "GeoSketchCoreModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string

class GEOSKETCHCORE_EXPORT vtkStrokeSource : public vtkPolyDataAlgorithm
{
public:
  static vtkStrokeSource* New();
  vtkTypeMacro(vtkStrokeSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The map sketch document to read.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /**
   * The message of the last failure ("" after a successful update).
   */
  const char* GetLastError() { return this->LastError.c_str(); }

protected:
  vtkStrokeSource();
  ~vtkStrokeSource() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  std::string LastError;

private:
  vtkStrokeSource(const vtkStrokeSource&) = delete;
  void operator=(const vtkStrokeSource&) = delete;
};

#endif
