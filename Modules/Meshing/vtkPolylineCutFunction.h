/**
 * @class   vtkPolylineCutFunction
 * @brief   the vertical cut along a map polyline as an implicit function
 *
 * The signed horizontal distance to the vertical surface through a polyline
 * (geosketch::PolylineCut, Modules/Meshing/Kernel/PolylineCut.h): the
 * polyline's first and last segments are continued to infinity as rays, so
 * the surface divides space in two. The function is positive on the
 * right-hand side of the drawing direction (the part `render --cut` removes,
 * cli.md) and negative on the left; its gradient is horizontal and of unit
 * length. For a line that crosses itself (or whose rays cross it) the sign
 * follows the even-odd rule documented in PolylineCut.h.
 *
 * SetPoints gives the polyline (z is ignored; consecutive repeated points
 * are dropped). The kernel cut is rebuilt on the first evaluation after the
 * points (or the function) change, once, also when the first evaluations
 * come from several threads (vtkSampleFunction, clipping filters). Fewer than
 * two distinct points is an error: GetLastError() says so and the function
 * is 0 everywhere.
 */
#ifndef vtkPolylineCutFunction_h
#define vtkPolylineCutFunction_h

#include "GeoSketchMeshingModule.h" // For export macro
#include "vtkImplicitFunction.h"
#include "vtkSmartPointer.h" // For members

#include <atomic> // For std::atomic
#include <memory> // For std::shared_ptr
#include <mutex>  // For std::mutex
#include <string> // For std::string

class vtkPoints;

namespace geosketch
{
class PolylineCut;
}

class GEOSKETCHMESHING_EXPORT vtkPolylineCutFunction : public vtkImplicitFunction
{
public:
  static vtkPolylineCutFunction* New();
  vtkTypeMacro(vtkPolylineCutFunction, vtkImplicitFunction);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The polyline in drawing order; z is ignored. */
  void SetPoints(vtkPoints* points);
  vtkPoints* GetPoints();
  ///@}

  /** Includes the points' modification time. */
  vtkMTimeType GetMTime() override;

  using vtkImplicitFunction::EvaluateFunction;
  double EvaluateFunction(double x[3]) override;
  void EvaluateGradient(double x[3], double g[3]) override;

  /** Why the polyline cannot be used (empty when it can); evaluates the cut
   * first. */
  const char* GetLastError();

  /** Whether the line with its rays crosses itself (the even-odd rule decides
   * the sign). */
  bool GetSelfIntersecting();

protected:
  vtkPolylineCutFunction();
  ~vtkPolylineCutFunction() override;

  /** The kernel cut for the current points (null when they cannot be used). */
  std::shared_ptr<const geosketch::PolylineCut> Cut();

  vtkSmartPointer<vtkPoints> Points;
  std::string LastError;
  std::shared_ptr<const geosketch::PolylineCut> Built;
  std::atomic<vtkMTimeType> BuildTime{ 0 };
  std::mutex BuildMutex; // first evaluations may come from several threads

private:
  vtkPolylineCutFunction(const vtkPolylineCutFunction&) = delete;
  void operator=(const vtkPolylineCutFunction&) = delete;
};

#endif
