/**
 * @class   vtkLayerCakeSource
 * @brief   a geosketch-section/1 document as textured layer blocks
 *
 * vtkLayerCakeSource reads a section sketch (../shared/spec/section-sketch.md)
 * from FileName, or from DocumentText when that is set, applies its strokes
 * in order (boundary, redraw, fold, fault, texture, draw; a stroke that
 * breaks a rule is left out and reported), triangulates the section with
 * CGAL's constrained Delaunay triangulation, refines it 1-to-4, maps each
 * texture piece conformally and extrudes each layer block to a closed solid.
 *
 * Output: a vtkMultiBlockDataSet of three blocks, "layers", "drawings" and
 * "faults".
 * "layers" holds one closed, outward-oriented vtkPolyData per layer block,
 * bottom layer first, blocks of a layer left to right, named `layer<i>` or
 * `layer<i>-<j>` when a fault split layer i. Point data: `TCoords` (texture
 * coordinates in pattern tiles of TileSize section units, active), `Normals`
 * (flat), `Elevation` (y). Cell data: `Face` (0 the section at z = 0, 1 its
 * copy at z = depth, 2 a wall facing sideways or down, 3 a wall facing up
 * inside the section, 4 the model's top). Field data: `Layer`, `Block`,
 * `Blocks` (of the layer), `Pattern` (a lithology name or ""), `Color`
 * (RGB 0..1) and `Opacity`. Points are repeated where the texture is
 * discontinuous (faces to walls, across faults); merging equal points gives
 * a closed 2-manifold. "drawings" holds one polyline per projected drawing
 * piece with field data `Color`, `Width` and `Stroke` (it is null when the
 * document has no `draw` stroke). "faults" holds the fault traces as line
 * segments on the face at z = depth (cell data `Stroke`; null without faults).
 *
 * After an update, the strokes' outcomes (GetStrokeAccepted, GetStrokeRule,
 * ...), the layers' blocks, LayerAt(x, y) and the texture map's quality can
 * be asked for. A document that breaks the specification makes the request
 * fail with an error naming the file and the JSON pointer (GetLastError()).
 */
#ifndef vtkLayerCakeSource_h
#define vtkLayerCakeSource_h

#include "GeoSketchLayerCakeModule.h" // For export macro
#include "vtkMultiBlockDataSetAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class GEOSKETCHLAYERCAKE_EXPORT vtkLayerCakeSource : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkLayerCakeSource* New();
  vtkTypeMacro(vtkLayerCakeSource, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The section sketch document to read. */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /** The document itself (JSON text); when set, FileName only names it in errors. */
  vtkSetStdStringFromCharMacro(DocumentText);
  vtkGetCharFromStdStringMacro(DocumentText);
  ///@}

  ///@{
  /**
   * The longest edge of the triangulation before its 1-to-4 refinement, in
   * section units (default 0: 1/40 of the section's diagonal).
   */
  vtkSetClampMacro(EdgeLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(EdgeLength, double);
  ///@}

  ///@{
  /** Section units one pattern tile spans (default 0: a quarter of the smaller of width and height). */
  vtkSetClampMacro(TileSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TileSize, double);
  ///@}

  ///@{
  /**
   * Pin the whole outline of each texture piece by arc length, as the paper
   * does, instead of only the layer's two boundaries (default off; see
   * Documentation/layer-cake.md).
   */
  vtkSetMacro(ArcLengthPins, bool);
  vtkGetMacro(ArcLengthPins, bool);
  vtkBooleanMacro(ArcLengthPins, bool);
  ///@}

  /** The message of the last failure ("" after a successful update). */
  const char* GetLastError() { return this->LastError.c_str(); }

  ///@{
  /**
   * The extrusion's depth (the block's extent along z), instead of the
   * document's `section.depth`; 0 (the default) keeps the document's.
   */
  vtkSetClampMacro(Depth, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Depth, double);
  ///@}

  ///@{
  /** What became of the document's strokes (after an update). */
  int GetNumberOfStrokes();
  std::string GetStrokeOperation(int stroke);
  bool GetStrokeAccepted(int stroke);
  /** The rule a rejected stroke broke ("" when accepted), and why. */
  std::string GetStrokeRule(int stroke);
  std::string GetStrokeMessage(int stroke);
  ///@}

  ///@{
  /** The layers, bottom-up, and how many blocks each has (after an update). */
  int GetNumberOfLayers();
  int GetNumberOfBlocks(int layer);
  ///@}

  /** The layer at a point (x, y) of the section, -1 outside it (after an update). */
  int LayerAt(double x, double y);

  ///@{
  /**
   * The texture map's quality over all layers without a texture stroke:
   * mean angle distortion in degrees and the number of flipped triangles.
   */
  double GetMeanAngleDistortion();
  int GetFlippedTriangles();
  ///@}

protected:
  vtkLayerCakeSource();
  ~vtkLayerCakeSource() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  double Depth = 0.0;
  std::string DocumentText;
  double EdgeLength = 0.0;
  double TileSize = 0.0;
  bool ArcLengthPins = false;
  std::string LastError;

private:
  vtkLayerCakeSource(const vtkLayerCakeSource&) = delete;
  void operator=(const vtkLayerCakeSource&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Model;
};

#endif
