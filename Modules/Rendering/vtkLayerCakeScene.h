/**
 * @class   vtkLayerCakeScene
 * @brief   the textbook block of a layer-cake model: patterned layers, outlines, drawings
 *
 * Fills a vtkRenderer with the output of vtkLayerCakeSource: each layer
 * block textured with its rock pattern (vtkLithologyPatternSource, tiles
 * repeated along the block's texture coordinates) or, for a layer without a
 * pattern, in its colour with its upper surfaces coloured by height (a
 * terrain ramp over the section's height); each at its layer's opacity; the
 * blocks' edges drawn as dark outlines; the fault traces in red on the
 * front face; the projected drawings as lines of their colour and width. View Front looks at the section's face (z = depth)
 * as it was sketched; Iso from the front, right and above.
 */
#ifndef vtkLayerCakeScene_h
#define vtkLayerCakeScene_h

#include "GeoSketchRenderingModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For members

class vtkMultiBlockDataSet;
class vtkRenderer;

class GEOSKETCHRENDERING_EXPORT vtkLayerCakeScene : public vtkObject
{
public:
  static vtkLayerCakeScene* New();
  vtkTypeMacro(vtkLayerCakeScene, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum View
  {
    Front = 0,
    Iso
  };

  /** The model, as vtkLayerCakeSource makes it ("layers" and "drawings"). */
  void SetModel(vtkMultiBlockDataSet* model);

  ///@{
  /** The view (default Iso). */
  vtkSetClampMacro(View, int, Front, Iso);
  vtkGetMacro(View, int);
  ///@}

  ///@{
  /** Pixels of a pattern tile (default 128). */
  vtkSetClampMacro(PatternSize, int, 16, 4096);
  vtkGetMacro(PatternSize, int);
  ///@}

  ///@{
  /** Draw the blocks' edges (default on). */
  vtkSetMacro(Outlines, bool);
  vtkGetMacro(Outlines, bool);
  vtkBooleanMacro(Outlines, bool);
  ///@}

  ///@{
  /**
   * Sample the pattern tiles through mipmaps (default on): smooth where a
   * tile is drawn smaller than its pixels. Off, a pattern seen from afar
   * flickers a little, but on software OpenGL the picture is drawn in a
   * third of the time.
   */
  vtkSetMacro(Mipmaps, bool);
  vtkGetMacro(Mipmaps, bool);
  vtkBooleanMacro(Mipmaps, bool);
  ///@}

  ///@{
  /**
   * Colour the upward faces of every block by height, patterned or not
   * (default off: only the layers without a pattern are coloured by height).
   */
  vtkSetMacro(HeightColors, bool);
  vtkGetMacro(HeightColors, bool);
  vtkBooleanMacro(HeightColors, bool);
  ///@}

  /**
   * Adds the actors to `renderer` and sets its camera and background. Add
   * the renderer to its window, sized, first: the front view fits the
   * window's aspect.
   */
  void Populate(vtkRenderer* renderer);

protected:
  vtkLayerCakeScene();
  ~vtkLayerCakeScene() override;

  vtkSmartPointer<vtkMultiBlockDataSet> Model;
  int View = Iso;
  int PatternSize = 128;
  bool Outlines = true;
  bool HeightColors = false;
  bool Mipmaps = true;

private:
  vtkLayerCakeScene(const vtkLayerCakeScene&) = delete;
  void operator=(const vtkLayerCakeScene&) = delete;
};

#endif
