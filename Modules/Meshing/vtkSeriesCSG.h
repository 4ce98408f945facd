/**
 * @class   vtkSeriesCSG
 * @brief   closed solids of the rocks of a map's geologic model
 *
 * A source: reads a geosketch-map/1 document (SetFileName), interprets it,
 * builds its geologic model and meshes every rock as a closed, outward
 * oriented triangle surface capped at the model box (the CSG of the
 * map-sketch paper along the series tree, per fault block, see
 * Modules/Meshing/Kernel/RockSolids.h). The output is a vtkMultiBlockDataSet
 * with one vtkPolyData block per rock that the sampling finds, in the
 * model's rock order (series by series, oldest first), each block named by
 * its rock (vtkCompositeDataSet::NAME()) and carrying cell data `rock` (the
 * name, vtkStringArray) and `series` (the series id of the interpret report),
 * and field data `Volume` (the volume the surface encloses) and `AgeRank`
 * (the rock's place in the age order of the whole model, oldest 0). Resolution is
 * the number of grid points across the model box (default 100 x 100 x 36).
 * The sampling and extraction run in parallel (vtkSMPTools); progress is
 * reported through UpdateProgress. A document that cannot be read, or a map
 * of which no series can be modelled, is an error (GetLastError()).
 *
 * A cut (SetCutFunction: any vtkImplicitFunction, such as
 * vtkPolylineCutFunction for the vertical cut along a sketched line, or a
 * vtkPlane) removes the part of the model where the function is positive.
 * It is one more term of every rock's CSG field, so each rock keeps a sharp,
 * flat face on the cut surface in its own cells: the section is capped and
 * coloured by rock with no separate capping step. The function is evaluated
 * from several threads at once (as vtkSampleFunction does) and should have a
 * bounded gradient (a distance or a plane).
 *
 * Volume (off by default) adds the tetrahedral solids: after the n surface
 * blocks (unchanged: blocks 0 to n-1 are the rocks' vtkPolyData as without
 * it, so whatever reads the surfaces reads them alike), n more blocks, one
 * per rock in the same order, named "<rock> (volume)": a
 * vtkUnstructuredGrid of VTK_TETRA cells filling that rock's surface
 * (CGAL Mesh_3, see Modules/Meshing/Kernel/RockVolumes.h), with the same
 * cell data `rock` and `series` and field data `AgeRank`, and field data
 * `Volume` the sum of its tetrahedra's volumes. VolumeSizeFactor scales the
 * tetrahedra's size bound, in mean edge lengths of the rock's surface.
 */
#ifndef vtkSeriesCSG_h
#define vtkSeriesCSG_h

#include "GeoSketchMeshingModule.h" // For export macro
#include "vtkMultiBlockDataSetAlgorithm.h"

#include <memory> // For std::shared_ptr
#include <string> // For std::string
#include <vector> // For std::vector

namespace geosketch
{
class GeologicModel;
}
class vtkImplicitFunction;

class GEOSKETCHMESHING_EXPORT vtkSeriesCSG : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkSeriesCSG* New();
  vtkTypeMacro(vtkSeriesCSG, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The map document. */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /** Grid points across the model box along x, y and z (each at least 2). */
  vtkSetVector3Macro(Resolution, int);
  vtkGetVector3Macro(Resolution, int);
  ///@}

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

#ifndef __VTK_WRAP__
  /**
   * Meshes a model built elsewhere instead of reading FileName (C++ only);
   * `seriesIds` are the interpret report's ids of its series. Null: read
   * FileName again.
   */
  void SetModel(std::shared_ptr<const geosketch::GeologicModel> model, std::vector<int> seriesIds);
#endif

  /** Why the last update failed (empty when it did not). */
  const char* GetLastError() { return this->LastError.c_str(); }

protected:
  vtkSeriesCSG();
  ~vtkSeriesCSG() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  int Resolution[3] = { 100, 100, 36 };
  bool Volume = false;
  double VolumeSizeFactor = 2.0;
  vtkImplicitFunction* CutFunction = nullptr;
  std::string LastError;
  std::shared_ptr<const geosketch::GeologicModel> Model;
  std::vector<int> SeriesIds;

private:
  vtkSeriesCSG(const vtkSeriesCSG&) = delete;
  void operator=(const vtkSeriesCSG&) = delete;
};

#endif
