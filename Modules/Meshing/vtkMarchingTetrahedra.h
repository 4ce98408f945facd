/**
 * @class   vtkMarchingTetrahedra
 * @brief   watertight iso-surfaces of image data by marching tetrahedra
 *
 * Extracts the iso-surface of a point scalar of a vtkImageData at Value:
 * every voxel is split into six tetrahedra along its main diagonal, the same
 * way in every voxel, so the output (triangles) is closed where the surface
 * does not leave the grid, 2-manifold and consistently oriented, with normals
 * (right-hand rule) toward higher values, and without the ambiguous cases of
 * marching cubes. Grid values equal to Value never yield degenerate
 * triangles (see Modules/Meshing/Kernel/MarchingTetrahedra.h). The kernel's
 * fast path runs its passes over rows of voxels in parallel (vtkSMPTools) and
 * writes the points and triangles straight into the output arrays. A
 * one-component double scalar is read in place; other types are copied to
 * double first.
 *
 * The output points are float by default, as vtkFlyingEdges3D's
 * (OutputPointsPrecision DEFAULT_PRECISION or SINGLE_PRECISION): computed in
 * double, then rounded; the diagonal of a quadrilateral is then chosen on the
 * rounded points, so in a near tie it can differ from the kernel's double
 * result. With DOUBLE_PRECISION the output is exactly the kernel's surface.
 * The triangles are stored with 32-bit offsets and connectivity
 * (vtkCellArray's 32-bit storage) when the ids fit, else 64-bit.
 *
 * The filter keeps its work buffers and the arrays of its last output: when
 * nothing else holds an array any more (the output was re-initialised for
 * the next run) the next run refills it instead of allocating, which saves
 * the page faults of fresh memory.
 *
 * The scalar is chosen with SetInputArrayToProcess (default: the active
 * point scalars). With ComputeNormals, point data "Normals" are the
 * normalised gradient of the field (central differences, interpolated along
 * the edge), pointing to higher values.
 */
#ifndef vtkMarchingTetrahedra_h
#define vtkMarchingTetrahedra_h

#include "GeoSketchMeshingModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class GEOSKETCHMESHING_EXPORT vtkMarchingTetrahedra : public vtkPolyDataAlgorithm
{
public:
  static vtkMarchingTetrahedra* New();
  vtkTypeMacro(vtkMarchingTetrahedra, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The iso-value. Default 0. */
  vtkSetMacro(Value, double);
  vtkGetMacro(Value, double);
  ///@}

  ///@{
  /**
   * vtkAlgorithm::SINGLE_PRECISION or DEFAULT_PRECISION (the default) for
   * float output points, DOUBLE_PRECISION for double.
   */
  vtkSetClampMacro(OutputPointsPrecision, int, SINGLE_PRECISION, DEFAULT_PRECISION);
  vtkGetMacro(OutputPointsPrecision, int);
  ///@}

  ///@{
  /** Point normals from the field's gradient. Default off. */
  vtkSetMacro(ComputeNormals, bool);
  vtkGetMacro(ComputeNormals, bool);
  vtkBooleanMacro(ComputeNormals, bool);
  ///@}

protected:
  vtkMarchingTetrahedra();
  ~vtkMarchingTetrahedra() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Value = 0.0;
  bool ComputeNormals = false;
  int OutputPointsPrecision = DEFAULT_PRECISION;

private:
  struct Internals;
  Internals* Internal;

  vtkMarchingTetrahedra(const vtkMarchingTetrahedra&) = delete;
  void operator=(const vtkMarchingTetrahedra&) = delete;
};

#endif
