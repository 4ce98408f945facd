/**
 * @class   vtkCutBlockScene
 * @brief   the block model as a live pipeline: z exaggeration, exploded gap,
 * plane cut with capped sections
 *
 * What `geosketch view` shows, without the interaction, so that it can be
 * tested: rock solids (a vtkMultiBlockDataSet as vtkSeriesCSG makes it) go
 * through vtkExplodeRocks (ZScale about the model's base, Gap per age rank)
 * and then vtkClipRocksWithPlane (the cut plane, each rock closed by its
 * flat section), into one actor whose blocks have their rocks' colours
 * (vtkGeologicBlockScene's legend colours, back faces culled), with
 * vtkGeologicBlockScene's legend and camera. The cut plane is given in the
 * coordinates of the scene as shown, after ZScale and Gap, which is where a
 * plane widget puts it; its normal points to the removed part. Changing any
 * parameter after Populate updates the actor at the next render.
 */
#ifndef vtkCutBlockScene_h
#define vtkCutBlockScene_h

#include "GeoSketchRenderingModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For members

class vtkActor;
class vtkClipRocksWithPlane;
class vtkExplodeRocks;
class vtkGeologicBlockScene;
class vtkMultiBlockDataSet;
class vtkRenderer;

class GEOSKETCHRENDERING_EXPORT vtkCutBlockScene : public vtkObject
{
public:
  static vtkCutBlockScene* New();
  vtkTypeMacro(vtkCutBlockScene, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The rock solids (one block per rock, field data `AgeRank`). */
  void SetSolids(vtkMultiBlockDataSet* solids);


  /** The camera's view (vtkGeologicBlockScene::View, default Iso). */
  void SetView(int view);

  /** Show the legend (default on). */
  void SetLegend(bool legend);

  ///@{
  /** Vertical exaggeration (default 1). */
  void SetZScale(double scale);
  double GetZScale();
  ///@}

  ///@{
  /** The exploded view's gap between consecutive rocks, in map units (default
   * 0). */
  void SetGap(double gap);
  double GetGap();
  ///@}

  ///@{
  /** The cut plane in scene coordinates: a point on it and the normal toward
   * the removed part. */
  void SetCutPlane(const double origin[3], const double normal[3]);
  void GetCutPlane(double origin[3], double normal[3]);
  ///@}

  ///@{
  /** Cut at all (default off). */
  void SetCutEnabled(bool enabled);
  bool GetCutEnabled();
  ///@}

  /** The rocks as shown: scaled, exploded and cut (up to date). */
  vtkMultiBlockDataSet* GetRocks();

  /** The bounds of the scene as shown, uncut (up to date). */
  void GetBounds(double bounds[6]);

  /** Adds the rocks' actor and the legend to `renderer` and sets its camera. */
  void Populate(vtkRenderer* renderer);

  /** The actor of the rocks (made by Populate; null before). */
  vtkActor* GetActor();

protected:
  vtkCutBlockScene();
  ~vtkCutBlockScene() override;

  vtkSmartPointer<vtkGeologicBlockScene> Style;
  vtkSmartPointer<vtkExplodeRocks> Explode;
  vtkSmartPointer<vtkClipRocksWithPlane> Clip;
  vtkSmartPointer<vtkActor> Actor;

private:
  vtkCutBlockScene(const vtkCutBlockScene&) = delete;
  void operator=(const vtkCutBlockScene&) = delete;
};

#endif
