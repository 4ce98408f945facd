/**
 * @class   vtkSeriesCSG
 * @brief   closed solids of the rocks of a map's geologic model
 *
 * The solids stage of the map pipeline: the geologic model in (the output
 * of vtkGeologicModelFilter, which carries the model and its samples,
 * vtkSampledModel), every rock out as a closed, outward oriented triangle
 * surface capped at the model box: the CSG of the map-sketch paper along
 * the series tree, per fault block, found exactly for the interpolated
 * functions on the model's grid (Modules/Meshing/Kernel/RockSolids.h). The
 * grid is the input's: its Resolution sets the solids' too.
 *
 * The output is a vtkMultiBlockDataSet with one vtkPolyData block per rock
 * that the sampling finds, in the model's rock order (series by series,
 * oldest first), each block named by its rock (vtkCompositeDataSet::NAME())
 * and carrying cell data `rock` (the name, vtkStringArray) and `series` (the
 * series id of the interpret report), and field data `Volume` (the volume
 * the surface encloses), `AgeRank` (the rock's place in the age order of
 * the whole model, oldest 0), `Color` (RGB in 0..1) and `Pattern` (the
 * rock's lithology or ""): the model's legend, so every picture and file
 * shows a rock in one colour (RockSolidBlocks.h). The extraction runs in
 * parallel (vtkSMPTools); progress is reported through UpdateProgress. An
 * input without a model, or a map of which no series can be modelled, is
 * an error (GetLastError()).
 *
 * Updating after a change upstream meshes again only the rocks whose
 * functions changed (RockMesher): a rock whose set is made of the same
 * sampled functions with the same iso-values is kept as it was.
 *
 * A cut (SetCutFunction: any vtkImplicitFunction, such as
 * vtkPolylineCutFunction for the vertical cut along a sketched line, or a
 * vtkPlane) removes the part of the model where the function is positive.
 * It is one more term of every rock's CSG field, so each rock keeps a sharp,
 * flat face on the cut surface in its own cells: the section is capped and
 * coloured by rock with no separate capping step. The function is evaluated
 * from several threads at once (as vtkSampleFunction does) and should have a
 * bounded gradient (a distance or a plane); its MTime is part of the
 * filter's.
 *
 * Volume (off by default) adds the tetrahedral solids: after the n surface
 * blocks (unchanged: blocks 0 to n-1 are the rocks' vtkPolyData as without
 * it, so whatever reads the surfaces reads them alike), n more blocks, one
 * per rock in the same order, named "<rock> (volume)": a
 * vtkUnstructuredGrid of VTK_TETRA cells filling that rock's surface
 * (CGAL Mesh_3, see Modules/Meshing/Kernel/RockVolumes.h), with the same
 * cell and field data, and field data `Volume` the sum of its tetrahedra's
 * volumes. VolumeSizeFactor scales the tetrahedra's size bound, in mean
 * edge lengths of the rock's surface.
 */
#ifndef vtkSeriesCSG_h
#define vtkSeriesCSG_h

#include "GeoSketchMeshingModule.h" // For export macro
#include "vtkMultiBlockDataSetAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class vtkImplicitFunction;

class GEOSKETCHMESHING_EXPORT vtkSeriesCSG : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkSeriesCSG* New();
  vtkTypeMacro(vtkSeriesCSG, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Add a tetrahedral solid block per rock (default off). */
  vtkSetMacro(Volume, bool);
  vtkGetMacro(Volume, bool);
  vtkBooleanMacro(Volume, bool);
  ///@}

  ///@{
  /**
   * Size bound of the tetrahedra in mean surface edge lengths of each rock
   * (default 2, RockVolumeOptions::sizeFactor).
   */
  vtkSetClampMacro(VolumeSizeFactor, double, 0.1, 100.0);
  vtkGetMacro(VolumeSizeFactor, double);
  ///@}

  ///@{
  /** The cut (none by default): the part where it is positive is removed. */
  void SetCutFunction(vtkImplicitFunction* cut);
  vtkGetObjectMacro(CutFunction, vtkImplicitFunction);
  ///@}

  /** Includes the cut function's modification time. */
  vtkMTimeType GetMTime() override;

  /**
   * Rocks meshed in the last update, and rocks kept as they were from the
   * update before.
   */
  vtkGetMacro(NumberOfRocksMeshed, int);
  vtkGetMacro(NumberOfRocksKept, int);

  /** Why the last update failed (empty when it did not). */
  const char* GetLastError() { return this->LastError.c_str(); }

protected:
  vtkSeriesCSG();
  ~vtkSeriesCSG() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool Volume = false;
  double VolumeSizeFactor = 2.0;
  vtkImplicitFunction* CutFunction = nullptr;
  std::string LastError;
  int NumberOfRocksMeshed = 0, NumberOfRocksKept = 0;

private:
  struct Internals;
  std::unique_ptr<Internals> Internal;
  vtkSeriesCSG(const vtkSeriesCSG&) = delete;
  void operator=(const vtkSeriesCSG&) = delete;
};

#endif
