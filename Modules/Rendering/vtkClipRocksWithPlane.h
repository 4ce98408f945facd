/**
 * @class   vtkClipRocksWithPlane
 * @brief   rock solids cut by a plane, each closed again by its section
 *
 * Input: rock solids as vtkSeriesCSG (or vtkExplodeRocks) makes them, a
 * vtkMultiBlockDataSet of one closed vtkPolyData per rock. Output: the same
 * blocks (names and field data kept), each clipped by the plane and closed
 * again by a flat cap where the plane crosses it (the rock's section),
 * triangulated in the plane on the clipped surface's own points by CGAL's
 * constrained Delaunay triangulation (geosketch::clipWithPlane,
 * geosketch::capSection), so every rock stays a closed 2-manifold surface.
 * A point of the rock on the plane (within 1e-9 of the distance from the
 * plane's origin to the rock's farthest point, geosketch::OnPlane) is kept
 * as it is and the section passes through it, so a plane through the
 * rock's points, along its edges or along its faces (the grid's nodes on
 * the box's faces, a contact lying in the plane) makes no new point on an
 * old one; where the part kept touches itself at such a point, each side
 * has its own copy of it. (vtkPolyDataPlaneClipper, which this replaces,
 * puts such a point on one side by its rounding or by its value of 0, and
 * a new point on every edge from it across the plane, each at the point:
 * one per edge, so those sections had several points in one place.
 * vtkClipClosedSurface's ear cutting fails on long sections with small
 * features; its caps remain the fallback, with a warning, when the
 * section's loops are not simple: a surface that crosses itself.) The part
 * on the side the normal points to is removed; the cap faces the normal.
 * Cell data `section` (unsigned char) is 1 on cap cells and 0 on the
 * rock's own surface, so a mapper can tell them apart; each block carries
 * one rock, so a cap shows in its rock's colour. Every named cell array
 * of the rock (`rock`, `series`, `color`, any other) is carried to every
 * cell, caps included, with the value of the rock's first cell: the rock's
 * arrays hold one value per rock. The field data is kept as it is; point
 * data is not passed (interpolated surface normals would shade the flat
 * caps). A rock entirely on the removed side becomes an empty block, and a
 * block that is not a vtkPolyData (a "(volume)" grid) a null one, its name
 * kept. With Clipping off the polydata blocks pass unchanged (with
 * `section` 0).
 */
#ifndef vtkClipRocksWithPlane_h
#define vtkClipRocksWithPlane_h

#include "GeoSketchRenderingModule.h" // For export macro
#include "vtkMultiBlockDataSetAlgorithm.h"

class GEOSKETCHRENDERING_EXPORT vtkClipRocksWithPlane : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkClipRocksWithPlane* New();
  vtkTypeMacro(vtkClipRocksWithPlane, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** A point of the plane (default 0, 0, 0). */
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  ///@{
  /** The plane's normal, toward the removed part (default 0, 1, 0: the north is
   * removed). */
  vtkSetVector3Macro(Normal, double);
  vtkGetVector3Macro(Normal, double);
  ///@}

  ///@{
  /** Cut at all (default on). */
  vtkSetMacro(Clipping, bool);
  vtkGetMacro(Clipping, bool);
  vtkBooleanMacro(Clipping, bool);
  ///@}

protected:
  vtkClipRocksWithPlane();
  ~vtkClipRocksWithPlane() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Origin[3] = { 0, 0, 0 };
  double Normal[3] = { 0, 1, 0 };
  bool Clipping = true;

private:
  vtkClipRocksWithPlane(const vtkClipRocksWithPlane&) = delete;
  void operator=(const vtkClipRocksWithPlane&) = delete;
};

#endif
