/**
 * @class   vtkSampledModel
 * @brief   a map's geologic model and its samples, handed down a pipeline
 *
 * What vtkGeologicModelFilter made: the document, its interpretation, the
 * geologic model (geosketch::MapModel), its legend (each rock's colour,
 * pattern, series and age rank, decided once) and the model sampled on the
 * grid of its output (geosketch::ModelSamples), shared read-only. It rides
 * on the information of the filter's output (MODEL()), so that the solids
 * downstream (vtkSeriesCSG, vtkGeologicFieldImplicit) take the model as it
 * is. A filter in between that copies the data drops it.
 */
#ifndef vtkSampledModel_h
#define vtkSampledModel_h

#include "GeoSketchMeshingModule.h" // For export macro
#include "vtkObject.h"

#include <memory> // For std::shared_ptr
#include <vector> // For std::vector

namespace geosketch
{
struct MapModel;
struct ModelSamples;
struct LegendRock;
}
class vtkDataObject;
class vtkInformationObjectBaseKey;

class GEOSKETCHMESHING_EXPORT vtkSampledModel : public vtkObject
{
public:
  static vtkSampledModel* New();
  vtkTypeMacro(vtkSampledModel, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The key on a data object's information. */
  static vtkInformationObjectBaseKey* MODEL();
  /** The model on a data object, or null. */
  static vtkSampledModel* GetFrom(vtkDataObject* data);
  /** Puts it on a data object (null: takes it off). */
  static void SetOn(vtkDataObject* data, vtkSampledModel* model);

  /** Rocks, series and fault blocks of the model. */
  int GetNumberOfRocks();
  int GetNumberOfSeries();
  int GetNumberOfFaultBlocks();
  /** The name of rock r (the model's order; "" out of range). */
  const char* GetRockName(int r);

#ifndef __VTK_WRAP__
  std::shared_ptr<const geosketch::MapModel> Model;
  std::shared_ptr<const std::vector<geosketch::LegendRock>> Legend;
  std::shared_ptr<const geosketch::ModelSamples> Samples;
#endif

protected:
  vtkSampledModel() = default;
  ~vtkSampledModel() override = default;

private:
  vtkSampledModel(const vtkSampledModel&) = delete;
  void operator=(const vtkSampledModel&) = delete;
};

#endif
