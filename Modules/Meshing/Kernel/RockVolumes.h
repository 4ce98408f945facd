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
// within `distance` of it, so sharp edges are cut by at most about that
// distance. The boundary is closed (every edge used as often in each
// direction) but not always 2-manifold: a few edges of a planar dip's rock
// (8 at 21x11x9) are shared by four boundary faces. Refining until it is
// (CGAL::parameters::manifold()) does not end within minutes on the
// marching-tetrahedra surfaces, so it is not asked for.
//
// Sharp features: with featureAngle > 0, surface edges whose triangles'
// normals turn by more than that are polylines the mesher protects first
// (weighted points along them), so the boundary keeps them sharp. That is
// off by default: the marching-tetrahedra surfaces of RockSolids.h have
// needle triangles along their creases (about one in seven on a planar dip
// at 21x11x9), whose normals make short, spurious sharp edges and corners
// 0.05 m apart; CGAL 5.5's protection then refines without end (more than
// ten minutes on 8730 triangles). On clean surfaces (a box) it works.
//
// Size: `size` bounds the circumradius of the tetrahedra and of the
// boundary facets and the spacing along features. By default it is
// `sizeFactor` times the mean edge length of the surface (the marching
// tetrahedra make edges of about the grid spacing, so the volume mesh is a
// little coarser than the sampling and its boundary keeps the surface's
// detail through the distance bound, a twentieth of the size by default).
// Exudation (sliver removal by weights) is on, perturbation off: on a
// planar dip at 21x11x9 refinement takes 0.16 s, exudation 0.5 s more,
// perturbation several seconds more.
//
// Known limit: a rock surface that Mesh_3's initial points miss (its
// random rays from the centre of the bounding box) gives no tetrahedra
// (std::runtime_error): Limestone of Data/maps/fig14-complex.json at
// 50x50x18 does.
//
// Reproducible: the mesher's random choices start from a fixed seed.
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
  /// Surface edges whose two triangles' normals differ by more than this
  /// (degrees) are kept as sharp features; 0: none (the default, see above).
  double featureAngle = 0.0;
  /// Bound on the radius-edge ratio of the tetrahedra (at least 2 for the
  /// refinement to end).
  double radiusEdgeRatio = 3.0;
  /// Sliver removal: perturbation of vertices, then exudation (weights).
  bool perturb = false;
  bool exude = true;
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
};

/// The tetrahedra filling a closed surface (every undirected edge shared by
/// exactly two triangles, oppositely oriented; several components allowed).
/// Throws std::invalid_argument naming the first offending edge for an
/// open, non-manifold or inconsistently oriented surface, an empty one, or
/// a size that is not positive; std::runtime_error when the mesher finds no
/// interior (a surface thinner than the size everywhere).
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
