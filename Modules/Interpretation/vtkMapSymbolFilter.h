/**
 * @class   vtkMapSymbolFilter
 * @brief   the map symbols drawn in a sketch, recognized: one point each
 *
 * Input: the strokes' polydata (vtkStrokeSource, or any polydata with its
 * arrays, StrokePolyData.h). Its groups of `symbol` and `base` strokes
 * (map-sketch.md "Symbol strokes") are recognized (SymbolRecognizer.h) and
 * given their dips from the `angle` strokes after them (HandwrittenAngle.h),
 * as the map's interpretation reads them (SymbolInterpretation.h).
 *
 * Output: one vertex per group at the map's top, where the symbol stands
 * (a dip-strike's strike line at its tick, a fold's or fault's fixed part
 * on its trace, a dome's or basin's centre; an unrecognized group at the
 * middle of its strokes), with point data
 * - `type` (string): the symbol, or "unrecognized";
 * - `best` (string): the nearest symbol, recognized or not; `score` (double):
 *   its distance D_t;
 * - `dip` (double, degrees; NaN where none is read or needed),
 *   `dip_direction` (double, azimuth; dip-strike only, NaN otherwise),
 *   `hanging_wall` (string, "left" or "right" of the trace; faults only);
 * - `normal` (3 components): the upward unit normal of the bedding
 *   (dip-strike) or of the fault plane (its hanging wall side up), for
 *   glyphs; (0, 0, 0) where there is no plane (folds, domes, basins, a
 *   missing dip);
 * - `strike` (3 components): the unit strike (right-hand rule) where there
 *   is a plane;
 * - `first_stroke` (int): the group's first stroke (its `Order`).
 * Output port 1: the traces of the recognized folds and faults as lines
 * (simplified as the interpretation takes them) with cell data `type` and
 * `first_stroke`.
 *
 * A group read before with the same strokes is not read again. A document
 * that breaks the specification fails the request (GetLastError()).
 */
#ifndef vtkMapSymbolFilter_h
#define vtkMapSymbolFilter_h

#include "GeoSketchInterpretationModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class GEOSKETCHINTERPRETATION_EXPORT vtkMapSymbolFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkMapSymbolFilter* New();
  vtkTypeMacro(vtkMapSymbolFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The symbols' points (port 0) and the traces (port 1). */
  vtkPolyData* GetSymbolsOutput() { return this->GetOutput(0); }
  vtkPolyData* GetTracesOutput() { return this->GetOutput(1); }

  /** Groups recognized as symbols, and those not, in the last update. */
  vtkGetMacro(NumberOfRecognizedSymbols, int);
  vtkGetMacro(NumberOfUnrecognizedGroups, int);
  /** Groups read in the last update, and those kept from the one before. */
  vtkGetMacro(NumberOfGroupsRead, int);
  vtkGetMacro(NumberOfGroupsKept, int);

  /** Why the last update failed (empty when it did not). */
  const char* GetLastError() { return this->LastError.c_str(); }

protected:
  vtkMapSymbolFilter();
  ~vtkMapSymbolFilter() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfRecognizedSymbols = 0;
  int NumberOfUnrecognizedGroups = 0;
  int NumberOfGroupsRead = 0;
  int NumberOfGroupsKept = 0;
  std::string LastError;

private:
  struct Internals;
  std::unique_ptr<Internals> Internal;
  vtkMapSymbolFilter(const vtkMapSymbolFilter&) = delete;
  void operator=(const vtkMapSymbolFilter&) = delete;
};

#endif
