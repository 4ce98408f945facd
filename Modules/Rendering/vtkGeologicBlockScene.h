/**
 * @class   vtkGeologicBlockScene
 * @brief   the block model of a map: rock solids in rock colours, a legend
 *
 * Fills a vtkRenderer with the rock solids of a vtkMultiBlockDataSet as
 * vtkSeriesCSG makes them (one closed vtkPolyData per rock, blocks named by
 * rock, cell data `series`): one actor per rock in its colour, a legend with
 * the rock names in age order (youngest at the top) grouped by series, and a
 * camera for the chosen view. Each rock's colour is its block's field data
 * `Color` (the model's legend decided it, RockSolidBlocks.h), and the
 * legend's order its `AgeRank`; blocks without them (a file from elsewhere)
 * take a fixed palette in block order. ZScale exaggerates z.
 */
#ifndef vtkGeologicBlockScene_h
#define vtkGeologicBlockScene_h

#include "GeoSketchRenderingModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For members

#include <string> // For std::string
#include <vector> // For std::vector

class vtkMultiBlockDataSet;
class vtkRenderer;

class GEOSKETCHRENDERING_EXPORT vtkGeologicBlockScene : public vtkObject
{
public:
  static vtkGeologicBlockScene* New();
  vtkTypeMacro(vtkGeologicBlockScene, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum View
  {
    Iso = 0,
    Top,
    North,
    South,
    East,
    West
  };

  /** The rock solids (one block per rock, in age order within each series). */
  void SetSolids(vtkMultiBlockDataSet* solids);

  ///@{
  /** Vertical exaggeration (default 1). */
  vtkSetMacro(ZScale, double);
  vtkGetMacro(ZScale, double);
  ///@}

  ///@{
  /** The view (default Iso: from the south-west, above). */
  vtkSetClampMacro(View, int, Iso, West);
  vtkGetMacro(View, int);
  ///@}

  ///@{
  /** Show the legend (default on). */
  vtkSetMacro(Legend, bool);
  vtkGetMacro(Legend, bool);
  vtkBooleanMacro(Legend, bool);
  ///@}

  /** Adds the actors and the legend to `renderer` and sets its camera. */
  void Populate(vtkRenderer* renderer);

  /**
   * The parts of Populate for scenes that draw the rocks themselves
   * (vtkCutBlockScene): the colour of block `block` of the solids (its
   * `Color`, else the palette), the legend alone, and the camera of View aimed at
   * `bounds` (xmin, xmax, ymin, ymax, zmin, zmax) with the renderer's
   * background.
   */
  void GetRockColor(unsigned int block, double rgb[3]);
  void AddLegend(vtkRenderer* renderer);
  void PlaceCamera(vtkRenderer* renderer, const double bounds[6]);

protected:
  vtkGeologicBlockScene();
  ~vtkGeologicBlockScene() override;

  /** A rock of the legend: block, name, series, colour. */
  struct Rock
  {
    unsigned int block;
    std::string name;
    int series;
    int ageRank;
    double color[3];
  };
  /** The non-empty blocks of the solids as legend entries, in block order. */
  std::vector<Rock> Rocks();

  vtkSmartPointer<vtkMultiBlockDataSet> Solids;
  double ZScale = 1.0;
  int View = Iso;
  bool Legend = true;

private:
  vtkGeologicBlockScene(const vtkGeologicBlockScene&) = delete;
  void operator=(const vtkGeologicBlockScene&) = delete;
};

#endif
