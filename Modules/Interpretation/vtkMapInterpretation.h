/**
 * @class   vtkMapInterpretation
 * @brief   a map document and its interpretation, handed down a pipeline
 *
 * What vtkContactGraphFilter made of its strokes: the document (every
 * stroke, structure and datum the strokes' polydata carries) and its
 * interpretation (the contacts graph, the series tree, the age order),
 * shared read-only. It rides on the information of the filter's outputs
 * (INTERPRETATION()), so that the model downstream (vtkGeologicModelFilter)
 * takes it as it is instead of interpreting the strokes again. A filter in
 * between that copies the data (a pass-through, a file) drops it, and the
 * regions or contacts it passes on are not strokes: the model filter then
 * reads its input as the strokes' polydata and fails the request ("the
 * strokes have no Pen cell data (use vtkStrokeSource)"). Connect the model
 * filter to the contacts graph directly; it interprets strokes itself only
 * when its input is the strokes' polydata (vtkStrokeSource's output or a
 * copy of it).
 *
 * The kernel objects are C++ only (geosketch::MapDocument,
 * geosketch::MapInterpretation); from Python, the summary getters.
 */
#ifndef vtkMapInterpretation_h
#define vtkMapInterpretation_h

#include "GeoSketchInterpretationModule.h" // For export macro
#include "vtkObject.h"

#include <memory> // For std::shared_ptr

namespace geosketch
{
struct MapDocument;
struct MapInterpretation;
}
class vtkDataObject;
class vtkInformationObjectBaseKey;

class GEOSKETCHINTERPRETATION_EXPORT vtkMapInterpretation : public vtkObject
{
public:
  static vtkMapInterpretation* New();
  vtkTypeMacro(vtkMapInterpretation, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The key on a data object's information. */
  static vtkInformationObjectBaseKey* INTERPRETATION();
  /** The interpretation on a data object, or null. */
  static vtkMapInterpretation* GetFrom(vtkDataObject* data);
  /** Puts it on a data object (null: takes it off). */
  static void SetOn(vtkDataObject* data, vtkMapInterpretation* interpretation);

  /** How many strokes, series and rejected strokes it has. */
  int GetNumberOfStrokes();
  int GetNumberOfSeries();
  int GetNumberOfRejectedStrokes();

#ifndef __VTK_WRAP__
  std::shared_ptr<const geosketch::MapDocument> Document;
  std::shared_ptr<const geosketch::MapInterpretation> Interpretation;
#endif

protected:
  vtkMapInterpretation() = default;
  ~vtkMapInterpretation() override = default;

private:
  vtkMapInterpretation(const vtkMapInterpretation&) = delete;
  void operator=(const vtkMapInterpretation&) = delete;
};

#endif
