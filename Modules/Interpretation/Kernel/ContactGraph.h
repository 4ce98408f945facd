// The contacts graph of a sketched geologic map (the map-sketch paper,
// section 6, and ../shared/spec/map-sketch.md "Contacts").
//
// The map boundary and the accepted contacts form a planar graph whose faces
// are the map's regions, each labelled with a rock. A contact stroke is
// inserted whole or not at all: the geologic rules are checked in the order of
// the specification and a stroke that breaks one leaves the graph as it was.
// Contacts that another contact ends against (T junctions) are
// unconformities; the regions connected without crossing an unconformity form
// a series, and the series form a tree (root = oldest).
//
// Geometry is exact where topology depends on it (CGAL arrangement on exact
// constructions); crossings are found through a uniform grid over the map, so
// inserting a contact costs time in the size of the stroke and of the regions
// it touches, not in the size of the whole map.
#pragma once

#include "Geometry2.h"
#include "MapDocument.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace geosketch
{
/// Rule identifiers of map-sketch.md, in the order they are checked.
namespace ContactRule
{
constexpr const char* OutsideMap = "outside-map";
constexpr const char* SelfIntersection = "self-intersection";
constexpr const char* SingleIntersection = "single-intersection";
constexpr const char* OpenCurve = "open-curve";
constexpr const char* RockAdjacentToItself = "rock-adjacent-to-itself";
constexpr const char* RockInTwoSeries = "rock-in-two-series";
}

/// The outcome of inserting one contact.
struct ContactInsertion
{
  bool accepted = false;
  std::string rule;    // empty when accepted
  std::string message; // why it was rejected, or what it did
  Polyline2 kept;      // the part of the curve that entered the graph
  bool closedLoop = false;
};

/// A region of the map: a face of the graph.
struct MapRegion
{
  /// rings[0] is the outer boundary (counter-clockwise), the others are holes
  /// (clockwise).
  std::vector<Polyline2> rings;
  std::string rock;
  int series = -1;
  double area = 0.0;
};

/// A maximal chain of graph edges of one contact.
struct ContactCurve
{
  int stroke = -1; // index of the stroke in the document
  bool unconformity = false;
  Polyline2 points;
};

/// One node of the series tree.
struct SeriesNode
{
  int id = 0;
  std::vector<std::string> rocks; // in order of first appearance on the map
  std::optional<int> parent;      // the series this one overlies
  std::optional<int> unconformity; // smallest stroke index of its bounding unconformity
};

/// What lies beyond the first contact a ray crosses.
struct RayCrossing
{
  Point2 point = Point2::Zero();
  double distance = 0.0;
  bool mapBoundary = false; // the ray leaves the map
  bool unconformity = false;
  int stroke = -1;
  std::string rock; // rock beyond the crossing (empty when leaving the map)
  int series = -1;
};

class ContactGraph
{
public:
  /// A graph holding only the map boundary; the whole map is `baseRock`.
  ContactGraph(const Box2& bounds, const std::string& baseRock);
  ~ContactGraph();
  /// A deep copy, independent of the original (contacts inserted into
  /// either leave the other as it was), that answers every query as the
  /// original does and takes the next contact with the same outcome: the
  /// arrangement copied, its edge grid listing the copy's edges in the same
  /// order, the names, unconformities, series and series tree copied.
  /// Fig. 14's graph (447 edges) copies in about half the time it takes to
  /// build from its strokes, and a copy holds about 0.8 MiB (contacts-graph.md,
  /// "Copies"). Copies share the exact numbers of their points (CGAL's lazy
  /// numbers, reference counted and safe across threads), so a ray's crossing
  /// point, taken from an interval those numbers tighten once evaluated
  /// exactly, comes out as it would from the original at that moment. Each
  /// graph, as before, is used by one thread at a time (its queries, and
  /// copying it, mark its edges).
  ContactGraph(const ContactGraph& other);
  ContactGraph& operator=(const ContactGraph& other);
  /// A deep copy (as the copy constructor), e.g. one per stroke for undo.
  std::unique_ptr<ContactGraph> clone() const;

  /// Inserts a processed contact curve (see processStroke). `rock` labels the
  /// new region; `side` chooses it (default: the smaller of the two).
  ContactInsertion insertContact(
    int stroke, const Polyline2& curve, const std::string& rock, Side side = Side::Unspecified);

  const Box2& bounds() const;

  /// The regions (bounded faces inside the map).
  std::vector<MapRegion> regions() const;
  /// The contacts as maximal polylines (the map boundary is not included).
  std::vector<ContactCurve> contacts() const;
  /// The series tree, roots first (ids are stable until the next insertion).
  std::vector<SeriesNode> series() const;
  /// Errors found while building the series tree (contradictory unconformities).
  std::vector<std::string> seriesErrors() const;

  /// The rock and series at a point of the map, or nothing outside it.
  struct Location
  {
    std::string rock;
    int series = -1;
  };
  /// (In double precision where the answer is certain with a margin,
  /// exactly where it is not.)
  std::optional<Location> locate(const Point2& p) const;
  /// The same by exact ray shooting only: slower, for checks.
  std::optional<Location> locateExactly(const Point2& p) const;

  /// The first contact (or the map boundary) that the ray from `from` along
  /// `direction` crosses; nothing when `from` is outside the map.
  std::optional<RayCrossing> firstCrossing(const Point2& from, const Point2& direction) const;

  /// Pairs of rocks of one series that share a conformable contact.
  std::vector<std::pair<std::string, std::string>> conformableNeighbours(int series) const;

  /// Number of graph edges (segments), for tests and benchmarks.
  std::size_t edgeCount() const;

private:
  struct Impl;
  std::unique_ptr<Impl> D;
};
}
