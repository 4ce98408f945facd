// Texture coordinates of the section's faces (the layer-cake paper, IV-C):
// each texture piece (a layer block cut along the faults) mapped by a
// least-squares conformal map whose boundary is pinned in v: the piece's
// bottom boundary to v = 0, its top boundary to v = t, where t is the
// piece's area over the mean length of the two (so the pattern keeps its
// size), its ends (section edges, faults) rising evenly from 0 to t; and
// u = 0 at the bottom's left end. u is free elsewhere, so the map can be
// conformal (v harmonic, u its conjugate) while the pattern's rows follow
// the layer.
// `arcLengthPins` pins the whole outline by arc length instead (u along the
// bottom and top, v along the ends), as the paper does; that forces the
// pattern to keep its length along both boundaries and shears it where the
// layer thins (documented in layer-cake.md with figures). A layer with a
// texture stroke takes its coordinates from the map of the strip between
// the stroke's guides instead (the same pinning, the guides as boundaries).
#pragma once

#include "ConformalMap.h"
#include "ConstrainedTriangulation.h"
#include "ParallelFor.h"
#include "SectionMesh.h"

#include <array>
#include <vector>

namespace geosketch
{
struct SectionTexture
{
  /// Per triangle corner of the mesh, in section units (divide by the
  /// pattern's tile size for texture coordinates).
  std::vector<std::array<Point2, 3>> uv;
  /// Pieces whose boundary was not one bottom run and one top run, mapped
  /// with two pins instead (the pattern then lies level).
  int levelPieces = 0;
};

struct SectionTextureOptions
{
  bool arcLengthPins = false;
};

/// The texture coordinates of the (refined) section mesh; the pieces are
/// mapped through `parallel`.
SectionTexture textureSection(const LayerCakeModel& model, const SectionMesh& mesh,
  const SectionTextureOptions& options = {}, const ParallelFor& parallel = sequentialFor);

/// The map of one strip: the region between `bottom` and `top` (x-ordered
/// polylines spanning [0, width]), its constraints snapped (curves closer than
/// `joinDistance` made one), triangulated and mapped as a piece is; the
/// strip's mesh and each point's uv. Guides that coincide give an empty strip.
struct StripMap
{
  PlanarMesh mesh;
  std::vector<Point2> uv;
  Polyline2 bottom, top;
  /// uv at any point: inside the strip from its triangle; above or below it,
  /// the uv where the vertical through the point meets the strip's edge,
  /// with v carried on at the edge's rate (so the map stays one to one).
  Point2 at(const Point2& p) const;
  /// The triangle holding p (or the one p is least outside of), and p's
  /// barycentric weights in it; -1 for an empty strip.
  int locate(const Point2& p, std::array<double, 3>& weights) const;
  std::vector<int> grid; // triangle lists per cell (for at())
  std::vector<int> gridStart;
  int nx = 0, ny = 0;
  Box2 bounds;
};
StripMap mapStrip(const Polyline2& bottom, const Polyline2& top, double width, double edgeLength,
  double joinDistance, const SectionTextureOptions& options = {});
}
