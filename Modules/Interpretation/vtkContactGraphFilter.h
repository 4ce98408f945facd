/**
 * @class   vtkContactGraphFilter
 * @brief   the contacts graph of a sketched map: regions, contacts, series
 *
 * Input: the strokes' polydata (vtkStrokeSource, or any polydata with its
 * arrays, StrokePolyData.h): the whole document. The document is
 * interpreted (MapInterpreter): the `contact` strokes inserted in `Order`
 * into the contacts graph with the processing and the geologic rules of
 * map-sketch.md (super-sampling, reverse Chaikin, trimming, rules), then the
 * series tree, the structures and the age order.
 *
 * Output port 0: the regions of the map, triangulated (holes respected), at
 * the map's elevation, with cell data `rock` (string), `series` (int, the
 * interpret report's id) and `region` (int). Output port 1: the accepted
 * contacts as polylines with cell data `unconformity` (0 or 1) and `stroke`
 * (the stroke's Order). Field data `RejectedStrokes` (int) and
 * `RejectedRules` (string) on port 1 list the strokes the rules rejected.
 * Both outputs carry the document and its interpretation
 * (vtkMapInterpretation) for the model downstream.
 *
 * Updating after a change of the strokes redoes only what it touches: the
 * graph is kept as it was after each stroke, so appending a stroke inserts
 * that stroke alone, and a stroke changed further back re-inserts the
 * strokes from there on. A document that breaks the specification fails
 * the request (GetLastError()).
 */
#ifndef vtkContactGraphFilter_h
#define vtkContactGraphFilter_h

#include "GeoSketchInterpretationModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class vtkMapInterpretation;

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

  /**
   * Contact strokes inserted into the graph in the last update, and those
   * whose graph was kept from the update before.
   */
  vtkGetMacro(NumberOfContactsInserted, int);
  vtkGetMacro(NumberOfContactsKept, int);

  /** Why the last update failed (empty when it did not). */
  const char* GetLastError() { return this->LastError.c_str(); }

  /**
   * The interpretation of the last update, as the outputs carry it (null
   * before one, or after a failure): for filters downstream in pipelines
   * that do not hand a data object's information on (ParaView's).
   */
  vtkMapInterpretation* GetInterpretation();

protected:
  vtkContactGraphFilter();
  ~vtkContactGraphFilter() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfRejectedStrokes = 0;
  int NumberOfContactsInserted = 0;
  int NumberOfContactsKept = 0;
  std::string LastError;
  vtkSmartPointer<vtkMapInterpretation> Interpretation;

private:
  struct Internals;
  std::unique_ptr<Internals> Internal;
  vtkContactGraphFilter(const vtkContactGraphFilter&) = delete;
  void operator=(const vtkContactGraphFilter&) = delete;
};

#endif
