/**
 * @class   vtkExplodeRocks
 * @brief   rock solids pulled apart in age order along z (exploded view)
 *
 * Input: rock solids as vtkSeriesCSG makes them (a vtkMultiBlockDataSet of
 * one vtkPolyData per rock, field data `AgeRank`). Output: the same blocks
 * (names kept), each scaled by ZScale in z about the base of the model and
 * then moved up by Gap times its age rank, so the oldest rock stays and
 * every younger one floats Gap higher than the one below it. Without
 * `AgeRank` the block order is the age order.
 */
#ifndef vtkExplodeRocks_h
#define vtkExplodeRocks_h

#include "GeoSketchRenderingModule.h" // For export macro
#include "vtkMultiBlockDataSetAlgorithm.h"

class GEOSKETCHRENDERING_EXPORT vtkExplodeRocks : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkExplodeRocks* New();
  vtkTypeMacro(vtkExplodeRocks, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The vertical gap between consecutive rocks, in map units (default 0). */
  vtkSetClampMacro(Gap, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Gap, double);
  ///@}

  ///@{
  /** Vertical exaggeration applied before the gaps (default 1). */
  vtkSetClampMacro(ZScale, double, 1e-6, VTK_DOUBLE_MAX);
  vtkGetMacro(ZScale, double);
  ///@}

protected:
  vtkExplodeRocks();
  ~vtkExplodeRocks() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Gap = 0.0;
  double ZScale = 1.0;

private:
  vtkExplodeRocks(const vtkExplodeRocks&) = delete;
  void operator=(const vtkExplodeRocks&) = delete;
};

#endif
