/**
 * @class   vtkStrokeSource
 * @brief   a geosketch-map/1 document as stroke polydata
 *
 * vtkStrokeSource reads a map sketch document (FileName, or DocumentText
 * with FileName naming it in errors) and produces the polydata the map
 * pipeline carries a document in (StrokePolyData.h): one polyline cell per
 * stroke, in drawing order, at the elevation of the map surface
 * (`map.top`), with cell data `Pen` (contact, symbol, base, angle, cut),
 * `Rock` and `Side` (strings, empty when absent), `Zoom` and `Group` (NaN
 * when absent) and `Order` (the stroke's index in the document), point
 * data `Time` (NaN when the stroke has no times); field data `MapBounds`
 * (xmin, ymin, xmax, ymax), `MapTop`, `MapBottom` and `BaseRock`, the
 * legend (`LegendRocks`, `LegendColors`, `LegendPatterns`,
 * `LegendThicknesses`), the structures (`Structures`, one JSON object
 * each), the column (`Column`) and the field data (`ContactObservations`,
 * `OrientationObservations` with their rocks).
 *
 * The output is the whole document: vtkContactGraphFilter and the model
 * downstream read everything from it, so it can be edited in place (a
 * stroke appended to a copy given to the next filter with SetInputData, a
 * point moved) or written to .vtp and read back.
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

  ///@{
  /**
   * The document itself, as JSON text (read instead of the file when set;
   * FileName then only names it in messages).
   */
  vtkSetStdStringFromCharMacro(DocumentText);
  vtkGetCharFromStdStringMacro(DocumentText);
  ///@}

  /**
   * Whether the file is a map sketch document (JSON whose `format` is
   * geosketch-map/...): 1, else 0. (How ParaView tells it from a section
   * sketch, both being .json.)
   */
  static int CanReadFile(const char* fileName);

  /**
   * The message of the last failure ("" after a successful update).
   */
  const char* GetLastError() { return this->LastError.c_str(); }

protected:
  vtkStrokeSource();
  ~vtkStrokeSource() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  std::string DocumentText;
  std::string LastError;

private:
  vtkStrokeSource(const vtkStrokeSource&) = delete;
  void operator=(const vtkStrokeSource&) = delete;
};

#endif
