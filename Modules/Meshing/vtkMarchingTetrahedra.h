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
 * triangles (see Modules/Meshing/Kernel/MarchingTetrahedra.h). The voxels are
 * processed in slabs in parallel (vtkSMPTools); the slabs are then joined.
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

private:
  vtkMarchingTetrahedra(const vtkMarchingTetrahedra&) = delete;
  void operator=(const vtkMarchingTetrahedra&) = delete;
};

#endif
