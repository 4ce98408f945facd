/**
 * @class   vtkGeologicModelFilter
 * @brief   the geologic model of a sketched map, as fields on a grid
 *
 * The model stage of the map pipeline: strokes (vtkStrokeSource, or any
 * polydata with its arrays) or their contacts graph (vtkContactGraphFilter,
 * whose interpretation it then takes as it is) in; the map's geologic
 * model (one HBRBF per series and per fault, fault displacement, CSG along
 * the series tree; implicit-model.md) out, sampled on a grid of Resolution
 * nodes across the model box:
 *
 * - a vtkImageData over the box with point data `series<id>` (double: the
 *   function of series <id>, the interpret report's id, at each node as in
 *   the node's fault block: exact near the bases of its rocks, interpolated
 *   far from them), `rock` (int: the rock at the node, an index into the
 *   field data `RockNames`, -1 where no rock is decided) and `block` (int:
 *   the node's fault block, 0 without faults);
 * - field data: the legend, one entry per rock in the model's order:
 *   `RockNames`, `RockColors` (RGB in 0..1), `RockPatterns`, `RockSeries`
 *   (series id), `RockAgeRanks` (place in the age order, oldest 0);
 * - the model itself on the output's information (vtkSampledModel), for
 *   vtkSeriesCSG and vtkGeologicFieldImplicit downstream.
 *
 * Updating after a change of the strokes redoes only what it touches: the
 * faults and series whose inputs changed are solved again
 * (GeologicModeller) and only the functions that changed are sampled again
 * (ModelSampler). A map of which no series can be modelled still gives its
 * grid (every node -1) with a warning; a document that cannot be used fails
 * the request (GetLastError()).
 */
#ifndef vtkGeologicModelFilter_h
#define vtkGeologicModelFilter_h

#include "GeoSketchMeshingModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class GEOSKETCHMESHING_EXPORT vtkGeologicModelFilter : public vtkImageAlgorithm
{
public:
  static vtkGeologicModelFilter* New();
  vtkTypeMacro(vtkGeologicModelFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Grid points across the model box along x, y and z (each at least 2; default 100 x 100 x 36). */
  vtkSetVector3Macro(Resolution, int);
  vtkGetVector3Macro(Resolution, int);
  ///@}

  ///@{
  /**
   * The functions are evaluated exactly every CoarseStep nodes and near
   * their iso-values, interpolated elsewhere (default 8; 1: exactly everywhere).
   */
  vtkSetClampMacro(CoarseStep, int, 1, 64);
  vtkGetMacro(CoarseStep, int);
  ///@}

  /** Whether any series of the map was built in the last update. */
  vtkGetMacro(AnythingBuilt, bool);
  /**
   * Series and faults solved again in the last update, and those kept from
   * the update before; series sampled again on the grid.
   */
  vtkGetMacro(NumberOfSeriesSolved, int);
  vtkGetMacro(NumberOfSeriesKept, int);
  vtkGetMacro(NumberOfFaultsSolved, int);
  vtkGetMacro(NumberOfSeriesSampled, int);

  /** Why the last update failed (empty when it did not). */
  const char* GetLastError() { return this->LastError.c_str(); }

protected:
  vtkGeologicModelFilter();
  ~vtkGeologicModelFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Resolution[3] = { 100, 100, 36 };
  int CoarseStep = 8;
  bool AnythingBuilt = false;
  int NumberOfSeriesSolved = 0, NumberOfSeriesKept = 0, NumberOfFaultsSolved = 0, NumberOfSeriesSampled = 0;
  std::string LastError;

private:
  struct Internals;
  std::unique_ptr<Internals> Internal;
  vtkGeologicModelFilter(const vtkGeologicModelFilter&) = delete;
  void operator=(const vtkGeologicModelFilter&) = delete;
};

#endif
