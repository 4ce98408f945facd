/**
 * @class   vtkPolylineCutRocks
 * @brief   rock solids cut along a vertical section under a map polyline
 *
 * Rock solids in (the output of vtkRockSolidsFilter, which carries the
 * model, vtkSampledModel), the same rocks out with the part on the right
 * of the polyline's drawing direction removed: each rock is meshed again
 * with the cut as one more term of its CSG (vtkSeriesCSG with a
 * vtkPolylineCutFunction), so its section along the cut is a sharp, capped
 * face in the rock's colour, as `geosketch render --cut` draws it.
 *
 * The polyline is given point by point (AddPolylinePoint(x, y), in map
 * coordinates; RemoveAllPolylinePoints). Without points the map's own
 * `cut` stroke is used (its last one, de-noised as contacts are); a map
 * without one passes the solids through uncut, with a warning.
 */
#ifndef vtkPolylineCutRocks_h
#define vtkPolylineCutRocks_h

#include "GeoSketchMeshingModule.h" // For export macro
#include "vtkMultiBlockDataSetAlgorithm.h"
#include "vtkNew.h" // For vtkNew

#include <string> // For std::string
#include <vector> // For std::vector

class vtkImageData;
class vtkPolylineCutFunction;
class vtkSeriesCSG;

class GEOSKETCHMESHING_EXPORT vtkPolylineCutRocks : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkPolylineCutRocks* New();
  vtkTypeMacro(vtkPolylineCutRocks, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The cut's polyline in drawing order (x, y); none: the map's cut stroke. */
  void AddPolylinePoint(double x, double y);
  void RemoveAllPolylinePoints();
  int GetNumberOfPolylinePoints() { return static_cast<int>(this->Polyline.size() / 2); }
  ///@}

  /** Whether the last update cut the rocks (false: no line, passed through). */
  vtkGetMacro(Cut, bool);

  /** Why the last update failed (empty when it did not). */
  const char* GetLastError() { return this->LastError.c_str(); }

protected:
  vtkPolylineCutRocks();
  ~vtkPolylineCutRocks() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::vector<double> Polyline;
  bool Cut = false;
  std::string LastError;

private:
  vtkNew<vtkImageData> Carrier;
  vtkNew<vtkPolylineCutFunction> Function;
  vtkNew<vtkSeriesCSG> Solids;
  vtkPolylineCutRocks(const vtkPolylineCutRocks&) = delete;
  void operator=(const vtkPolylineCutRocks&) = delete;
};

#endif
