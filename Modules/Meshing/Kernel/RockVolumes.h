// Tetrahedral solids of the rocks: the interior of one closed rock surface
// (RockSolid::mesh, RockSolids.h) filled with tetrahedra by CGAL's Delaunay
// refinement (Mesh_3 on a Polyhedral_mesh_domain_with_features_3).
//
// The surface is the domain: a point is inside when a ray from it crosses
// the surface an odd number of times, so a rock made of several closed
// components (fault blocks, pieces the topography cuts apart) is one domain
// of several parts, and neither the orientation of the triangles nor the
// order of the components matters. The boundary facets are restricted
// Delaunay facets: their vertices lie on the surface and their centres
// within `distance` of it.
//
// Sharp features (on by default, featureAngle 25 degrees: a 30-degree dip
// meeting a flat face turns the normals by 30; shallower creases are cut): the triangles
// are grouped into smooth patches (grown across edges whose normals turn by
// less than the angle); patches smaller than patchAreaFactor x size^2 (the
// needles and slivers along the creases of the marching-tetrahedra
// surfaces, whose normals mean nothing) join the neighbour they share the
// longest boundary with. The edges between patches, chained between corners
// (box corners, where a contact meets a box edge, ...), are the polylines
// Mesh_3 protects first; lines shorter than featureMergeFactor x size
// between two corners are collapsed and polyline vertices closer than that
// dropped. Protection balls are at least minimalBallFactor x size: without
// that bound CGAL 5.5 shrank them to the distance between nearby creases
// and refined without end.
//
// 2-manifold boundary: CGAL's manifold() criterion did not end (or failed
// an assertion, "already inserted on surface") on the Fig. 14 rocks, so the
// boundary edges of more than two faces left by the refinement are repaired
// afterwards (cells added or removed around the edge, the smaller volume
// change; each cell changed once at most). RockVolumeReport counts what is
// left (0 on the tests' surfaces and, at 50x50x18, on most Fig. 14 rocks).
//
// Size: `size` bounds the circumradius of the tetrahedra and of the
// boundary facets and the spacing along features. By default it is
// `sizeFactor` times the mean edge length of the surface (about the grid
// spacing); the facet distance is a twentieth of it. Exudation (sliver
// removal by weights) is on up to a smallest dihedral angle of sliverBound
// (10 degrees; with no bound it took 25 times longer on Fig. 14's Dolomite
// for the same worst tetrahedra), perturbation off.
//
// Reproducible: the mesher's random choices start from a fixed seed (CGAL's
// default random is thread-local, so rocks can be meshed in parallel).
#pragma once

#include "MarchingTetrahedra.h"

#include <array>
#include <cstdint>
#include <vector>

namespace geosketch
{
/// Points and tetrahedra (4 point ids each), every tetrahedron positively
/// oriented: ((p1 - p0) x (p2 - p0)) . (p3 - p0) > 0, VTK_TETRA's order.
struct TetrahedralMesh
{
  std::vector<Point3> points;
  std::vector<std::array<std::int64_t, 4>> tetrahedra;
};

struct RockVolumeOptions
{
  /// Bound on the circumradius of tetrahedra and boundary facets and on the
  /// spacing along features (model units); 0: sizeFactor times the mean
  /// edge length of the surface.
  double size = 0.0;
  double sizeFactor = 2.0;
  /// Bound on the distance of a boundary facet's centre to the surface, as
  /// a fraction of the size.
  double distanceFactor = 0.05;
  /// Edges between smooth patches whose normals differ by more than this
  /// (degrees) are kept as sharp features; 0: none.
  double featureAngle = 25.0;
  /// Patches smaller than this x size^2 are merged into a neighbour.
  double patchAreaFactor = 0.25;
  /// Feature lines and polyline segments shorter than this x size are
  /// collapsed.
  double featureMergeFactor = 0.05;
  /// Smallest protection ball radius, x size.
  double minimalBallFactor = 0.1;
  /// Bound on the radius-edge ratio of the tetrahedra (at least 2 for the
  /// refinement to end).
  double radiusEdgeRatio = 3.0;
  /// Sliver removal: perturbation of vertices, then exudation (weights).
  bool perturb = false;
  bool exude = true;
  /// Exudation stops once every tetrahedron's smallest dihedral angle is
  /// above this (degrees; 0: no bound).
  double sliverBound = 10.0;
  /// Boundary edges of more than two faces repaired (see above).
  bool repair = true;
  /// Seed of the mesher's random choices.
  unsigned seed = 0;
};

struct RockVolumeReport
{
  double size = 0.0;             // the size bound used
  std::size_t featureCurves = 0; // polylines of sharp edges kept as features
  // Wall-clock seconds of the phases.
  double domain = 0.0;    // the surface's AABB tree and its features
  double meshing = 0.0;   // protection, refinement and optimisation
  double repair = 0.0;    // the non-manifold edges' repair
  std::size_t repairedEdges = 0;    // non-manifold boundary edges repaired
  std::size_t nonManifoldEdges = 0; // boundary edges not of two faces, left
};

/// The tetrahedra filling a closed surface (every undirected edge shared by
/// exactly two triangles, oppositely oriented; several components allowed).
/// Throws std::invalid_argument naming the first offending edge for an
/// open, non-manifold or inconsistently oriented surface, an empty one, or
/// a size that is not positive; std::runtime_error when the mesher finds no
/// interior (a surface thinner than the size everywhere). Thread-safe:
/// separate surfaces can be meshed at the same time.
TetrahedralMesh tetrahedralize(
  const TriangleMesh& surface, const RockVolumeOptions& options = {}, RockVolumeReport* report = nullptr);

/// Volume of the tetrahedron (a, b, c, d): positive when it is positively oriented.
double tetrahedronVolume(const Point3& a, const Point3& b, const Point3& c, const Point3& d);

/// The sum of the tetrahedra's volumes.
double tetrahedraVolume(const TetrahedralMesh& mesh);

/// The boundary of a tetrahedral mesh: the faces used by one tetrahedron,
/// outward (their normals point out of their tetrahedra), on the mesh's
/// points (unused points stay).
TriangleMesh boundaryOf(const TetrahedralMesh& mesh);
}
