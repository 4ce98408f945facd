/**
 * @class   vtkHBRBFImplicit
 * @brief   a Hermite-Birkhoff RBF interpolant as a vtkImplicitFunction
 *
 * The function takes given values at some points and given gradients at
 * others (see Documentation/implicit-model.md): give the value constraints
 * (SetValuePoints, SetValues: one scalar per point) and the gradient
 * constraints (SetGradientPoints, SetGradients: three components per point),
 * and the bounds of the model box used to normalise the coordinates. The
 * system is solved when the function is first evaluated after a change (or
 * by Solve()); EvaluateFunction and EvaluateGradient then give the value and
 * gradient anywhere, so the function can drive vtkSampleFunction, clipping and
 * contouring. The batch form FunctionValue(vtkDataArray*, vtkDataArray*) is
 * evaluated in parallel with vtkSMPTools.
 *
 * A failed solve (no constraints, an undetermined system) reports an error;
 * the function is then 0 everywhere and GetLastError() says why.
 */
#ifndef vtkHBRBFImplicit_h
#define vtkHBRBFImplicit_h

#include "GeoSketchImplicitModule.h" // For export macro
#include "vtkImplicitFunction.h"
#include "vtkSmartPointer.h" // For members

#include <atomic> // For std::atomic
#include <memory> // For std::shared_ptr
#include <mutex>  // For std::mutex
#include <string> // For std::string

class vtkDataArray;
class vtkPoints;
namespace geosketch
{
class Hbrbf;
}

class GEOSKETCHIMPLICIT_EXPORT vtkHBRBFImplicit : public vtkImplicitFunction
{
public:
  static vtkHBRBFImplicit* New();
  vtkTypeMacro(vtkHBRBFImplicit, vtkImplicitFunction);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  using vtkImplicitFunction::EvaluateFunction;
  double EvaluateFunction(double x[3]) override;
  void EvaluateGradient(double x[3], double g[3]) override;

  using vtkImplicitFunction::FunctionValue;
  /**
   * Values at the points of `input` (3 components) into `output`, in parallel.
   */
  void FunctionValue(vtkDataArray* input, vtkDataArray* output) override;

  ///@{
  /**
   * The constraints. Changing them makes the next evaluation solve again.
   */
  void SetValuePoints(vtkPoints* points);
  void SetValues(vtkDataArray* values);
  void SetGradientPoints(vtkPoints* points);
  void SetGradients(vtkDataArray* gradients);
  ///@}

  ///@{
  /**
   * The model box (xmin, xmax, ymin, ymax, zmin, zmax) used to normalise
   * coordinates. Default: the bounding box of all constraint points.
   */
  vtkSetVector6Macro(ModelBounds, double);
  vtkGetVector6Macro(ModelBounds, double);
  ///@}

  /**
   * Solves now; false (with GetLastError()) when the system cannot be solved.
   */
  bool Solve();

  ///@{
  /**
   * Diagnostics of the last solve: largest residual at the value and gradient
   * constraints, and the LU estimate of the reciprocal condition number.
   */
  vtkGetMacro(MaxValueResidual, double);
  vtkGetMacro(MaxGradientResidual, double);
  vtkGetMacro(ReciprocalCondition, double);
  ///@}

  const char* GetLastError() { return this->LastError.c_str(); }

#ifndef __VTK_WRAP__
  /**
   * Uses an interpolant solved elsewhere (C++ only).
   */
  void SetInterpolant(std::shared_ptr<const geosketch::Hbrbf> interpolant);
#endif

protected:
  vtkHBRBFImplicit();
  ~vtkHBRBFImplicit() override;

  std::shared_ptr<const geosketch::Hbrbf> Interpolant();

  vtkSmartPointer<vtkPoints> ValuePoints;
  vtkSmartPointer<vtkDataArray> Values;
  vtkSmartPointer<vtkPoints> GradientPoints;
  vtkSmartPointer<vtkDataArray> Gradients;
  double ModelBounds[6] = { 0, -1, 0, -1, 0, -1 };
  double MaxValueResidual = 0.0;
  double MaxGradientResidual = 0.0;
  double ReciprocalCondition = 0.0;
  std::string LastError;
  std::shared_ptr<const geosketch::Hbrbf> Solved;
  std::atomic<vtkMTimeType> SolveTime{ 0 };
  std::mutex SolveMutex; // first evaluations may come from several threads

private:
  vtkHBRBFImplicit(const vtkHBRBFImplicit&) = delete;
  void operator=(const vtkHBRBFImplicit&) = delete;
};

#endif
