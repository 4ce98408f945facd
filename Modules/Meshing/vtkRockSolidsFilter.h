/**
 * @class   vtkRockSolidsFilter
 * @brief   the rock solids of a sketched map, from its strokes in one stage
 *
 * The model stage and the solids stage of the map pipeline in one filter,
 * for pipelines whose user wants solids from strokes without the grid in
 * between (ParaView's "GeoSketch Rock Solids"): the strokes' polydata in
 * (vtkStrokeSource's output, or vtkContactGraphFilter's, whose
 * interpretation is then taken as it is), the rocks out exactly as a
 * vtkGeologicModelFilter followed by a vtkSeriesCSG give them (one closed
 * vtkPolyData block per rock, named by the rock, with the same cell and
 * field data; with Volume on, the tetrahedral solids after them).
 *
 * The two stages are kept inside between updates, so a change of the
 * strokes solves, samples and meshes again only what it touches, as in the
 * two-stage pipeline. The output carries the model (vtkSampledModel), so a
 * vtkPolylineCutRocks downstream cuts the same model exactly.
 *
 * Several processes (MPI: pvbatch, pvserver): a request for piece k of N
 * is answered with the solids of that piece of the grid (GridPiece.h: the
 * grid split along its longer horizontal axis at coarse cells), each rock
 * open where the next piece goes on, its field data Volume the piece's share;
 * the pieces together are the one-process solids. The strokes are asked
 * for whole on every process.
 *
 * Errors (an unusable document, a resolution out of range, a map of which
 * no series can be modelled) fail the request with the reason in
 * GetLastError().
 */
#ifndef vtkRockSolidsFilter_h
#define vtkRockSolidsFilter_h

#include "GeoSketchMeshingModule.h" // For export macro
#include "vtkMultiBlockDataSetAlgorithm.h"
#include "vtkNew.h" // For vtkNew

#include <string> // For std::string

class vtkGeologicModelFilter;
class vtkSampledModel;
class vtkSeriesCSG;
class vtkTrivialProducer;

class GEOSKETCHMESHING_EXPORT vtkRockSolidsFilter : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkRockSolidsFilter* New();
  vtkTypeMacro(vtkRockSolidsFilter, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Grid nodes across the model box (default 100 x 100 x 36; each 2 to 2000). */
  vtkSetVector3Macro(Resolution, int);
  vtkGetVector3Macro(Resolution, int);
  ///@}

  ///@{
  /** Exact evaluations every CoarseStep nodes (default 8, 1 to 64), as vtkGeologicModelFilter. */
  vtkSetClampMacro(CoarseStep, int, 1, 64);
  vtkGetMacro(CoarseStep, int);
  ///@}

  ///@{
  /** The tetrahedral solids after the surfaces (default off), as vtkSeriesCSG. */
  vtkSetMacro(Volume, bool);
  vtkGetMacro(Volume, bool);
  vtkBooleanMacro(Volume, bool);
  ///@}

  /** Rocks meshed and kept in the last update, series solved again. */
  int GetNumberOfRocksMeshed();
  int GetNumberOfRocksKept();
  int GetNumberOfSeriesSolved();

  /** The model of the last update (null before one), as the output carries it. */
  vtkSampledModel* GetSampledModel();

  /** Why the last update failed (empty when it did not). */
  const char* GetLastError() { return this->LastError.c_str(); }

protected:
  vtkRockSolidsFilter();
  ~vtkRockSolidsFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Resolution[3] = { 100, 100, 36 };
  int CoarseStep = 8;
  bool Volume = false;
  std::string LastError;

private:
  vtkNew<vtkTrivialProducer> Strokes;
  vtkNew<vtkGeologicModelFilter> Model;
  vtkNew<vtkSeriesCSG> Solids;
  vtkRockSolidsFilter(const vtkRockSolidsFilter&) = delete;
  void operator=(const vtkRockSolidsFilter&) = delete;
};

#endif
