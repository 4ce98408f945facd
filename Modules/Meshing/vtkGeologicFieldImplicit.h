/**
 * @class   vtkGeologicFieldImplicit
 * @brief   one series' or one fault's function of a map's geologic model
 *
 * One function of the geologic model a vtkGeologicModelFilter made
 * (SetModelData: its output, which carries the model; see
 * Documentation/implicit-model.md), evaluated exactly, not from the grid:
 * - SetSeries(s): the HBRBF of series s at the point carried back through
 *   the faults that displace the series. The base of the series' rock of age
 *   a is the iso-surface GetSurfaceValue(a): contour there with
 *   vtkContourFilter after vtkSampleFunction, or clip with it.
 * - SetFault(k): the function of the fault given by structure index k (0 on
 *   the fault surface, positive on the hanging wall).
 * The function follows the model: evaluated after the model data changed
 * (the pipeline updated it), it takes the model as it is then.
 * EvaluateGradient gives the gradient of the series (or fault) HBRBF at the
 * restored point. Data without a model, or a series or fault that could not
 * be built, reports an error naming it; the function is then 0
 * everywhere and GetLastError() says why. FunctionValue over a whole array
 * runs in parallel (vtkSMPTools).
 */
#ifndef vtkGeologicFieldImplicit_h
#define vtkGeologicFieldImplicit_h

#include "GeoSketchMeshingModule.h" // For export macro
#include "vtkImplicitFunction.h"

#include <atomic> // For std::atomic
#include <memory> // For std::shared_ptr
#include <mutex>  // For std::mutex
#include <string> // For std::string

#include "vtkSmartPointer.h" // For vtkSmartPointer

class vtkDataObject;

class GEOSKETCHMESHING_EXPORT vtkGeologicFieldImplicit : public vtkImplicitFunction
{
public:
  static vtkGeologicFieldImplicit* New();
  vtkTypeMacro(vtkGeologicFieldImplicit, vtkImplicitFunction);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  using vtkImplicitFunction::EvaluateFunction;
  double EvaluateFunction(double x[3]) override;
  void EvaluateGradient(double x[3], double g[3]) override;
  using vtkImplicitFunction::FunctionValue;
  void FunctionValue(vtkDataArray* input, vtkDataArray* output) override;

  ///@{
  /**
   * The output of a vtkGeologicModelFilter (it carries the model,
   * vtkSampledModel). Update the filter before evaluating.
   */
  void SetModelData(vtkDataObject* data);
  vtkDataObject* GetModelData();
  ///@}

  /** Includes the model data's modification time. */
  vtkMTimeType GetMTime() override;

  /** Evaluate series `s` (an id of the interpret report). Default 0. */
  void SetSeries(int s);
  /** Evaluate the fault of structure index `k` instead. */
  void SetFault(int k);
  vtkGetMacro(Series, int);
  vtkGetMacro(Fault, int);

  /** Builds the model now; false (with GetLastError()) when it fails. */
  bool Update();

  ///@{
  /**
   * The series' rocks (oldest first) and the function value at the base of
   * each (for contouring). Valid after Update() or an evaluation.
   */
  int GetNumberOfRocks();
  const char* GetRockName(int age);
  double GetSurfaceValue(int age);
  ///@}

  /** The model box (xmin, xmax, ymin, ymax, zmin, zmax) of the map. */
  void GetModelBounds(double bounds[6]);

  const char* GetLastError() { return this->LastError.c_str(); }

protected:
  vtkGeologicFieldImplicit();
  ~vtkGeologicFieldImplicit() override;

  struct State;
  std::shared_ptr<const State> Built();

  vtkSmartPointer<vtkDataObject> ModelData;
  int Series = 0;
  int Fault = -1;
  std::string LastError;
  std::shared_ptr<const State> Current;
  std::atomic<vtkMTimeType> BuildTime{ 0 };
  std::mutex BuildMutex;

private:
  vtkGeologicFieldImplicit(const vtkGeologicFieldImplicit&) = delete;
  void operator=(const vtkGeologicFieldImplicit&) = delete;
};

#endif
