// The layer-cake model of a section document: its strokes applied in order
// (../shared/spec/section-sketch.md "Operations"), giving the boundary curves,
// the faults and the texture and drawing strokes; and the layer at a point.
#pragma once

#include "SectionDocument.h"

#include <string>
#include <vector>

namespace geosketch
{
/// What became of one stroke: accepted, or rejected by a rule
/// (`self-intersection`, `not-a-function-of-x`, `boundaries-cross`,
/// `no-such-boundary`, `no-such-layer`, `fault-crosses-nothing`).
struct SectionStrokeOutcome
{
  int index = 0;
  SectionOp op = SectionOp::Boundary;
  bool accepted = true;
  std::string rule;
  std::string message;
};

struct LayerCakeFault
{
  int stroke = 0;
  /// The fault curve as the faults after it displaced it: its pieces, each
  /// with the points where the boundaries met it inserted. An end drawn on
  /// (or beyond) the section's edge is carried on beyond it by the section's
  /// diagonal, so a later fault that moves this one leaves no gap at the edge.
  std::vector<Polyline2> pieces;
  bool reverse = false; // convergent force: the hanging wall went up
  double slip = 0.0;    // displacement along the fault (the force's length)
  bool blind = false;   // its upper end stops below the section's top
  int hangingWallSide = 1; // +1: left of the curve's direction, -1 right
};

struct LayerTexture
{
  int stroke = 0;
  int layer = 0;
  /// The strip the texture follows, bottom then top guide, each ordered by x
  /// and spanning the section (one guide: its copies shifted below and above
  /// the layer).
  Polyline2 bottom, top;
};

struct ProjectedDrawing
{
  int stroke = 0;
  DrawView view = DrawView::Top;
  Polyline2 points;
  std::string color;
  double width = 1.0;
};

struct LayerCakeModel
{
  SectionFrame frame;
  /// Boundary curves by boundary index (the order the accepted boundary
  /// strokes were drawn), each a simple polyline from x = 0 to x = width.
  std::vector<Polyline2> boundaries;
  /// Boundary indices bottom-up: layer k lies above boundaries[order[k-1]]
  /// and below boundaries[order[k]].
  std::vector<int> order;
  std::vector<LayerCakeFault> faults;
  std::vector<LayerTexture> textures;
  std::vector<ProjectedDrawing> drawings;
  std::vector<SectionStrokeOutcome> strokes;

  int layerCount() const { return static_cast<int>(boundaries.size()) + 1; }
  /// The length below which two points count as one (1e-9 of the diagonal).
  double tolerance() const;
};

/// How finely boundaries are kept: the largest segment after densifying,
/// 1/150 of the section's larger side (documented in layer-cake.md).
double boundarySpacing(const SectionFrame& frame);

/// How close two curves may run before the meshing makes them coincide there
/// (1e-3 of the section's diagonal; a layer thinner than that vanishes where
/// it is): see snapConstraints.
double joinDistance(const SectionFrame& frame);

/// Applies the document's strokes in order. Never throws for a stroke that
/// breaks a rule: it is recorded as rejected and the rest is built.
LayerCakeModel buildLayerCake(const SectionDocument& document);

/// The layer at a point of the section (the number of boundary curves below
/// it), or -1 outside [0, width] x [0, height]. A point on a boundary belongs
/// to the layer above it.
int layerAt(const LayerCakeModel& model, const Point2& p);
}
