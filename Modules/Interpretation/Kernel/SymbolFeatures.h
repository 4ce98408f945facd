// The features a symbol is recognized by (symbols.md "Recognition", after
// the map-sketch paper and Glucksman): the fixed part's points aligned by
// PCA, each axis turned toward the half with more ink, scaled to the unit
// square; the crossings of 64 vertical lines with the strokes; the
// width-to-height ratio; and where and how often the fixed part crosses
// the base stroke.
//
// Choices where the paper is silent, kept the same for templates and
// sketches:
// - The strokes are resampled at an even spacing (at most 1/128 of their
//   total length, resampleEquidistant) before the PCA and the ink count, so
//   that "density" is ink and not the pen's speed.
// - Scaling keeps the shape: both axes are divided by the aligned box's
//   larger side, so x spans [-0.5, 0.5] and y a part of it; the ratio
//   carries the aspect.
// - A vertical line crosses a segment when its ends lie strictly on
//   either side of it (an end exactly on the line counts on the right).
// - The crossings with the base stroke are given by their count and their
//   mean position in the aligned frame (0, 0 when there are none), found on
//   the resampled strokes and the base stroke resampled at 256 points.
#pragma once

#include "Geometry2.h"

#include <array>
#include <vector>

namespace geosketch
{
constexpr int SymbolProfileBins = 64;

struct SymbolFeatureOptions
{
  /// Where the ink has no clear principal axis (its variances within 1.6
  /// of each other: a cross), align to the strokes' own dominant direction
  /// turned by 45 degrees instead of PCA's axis, which noise decides
  /// there. Off: the paper's PCA frame everywhere.
  bool alignIsotropicToStrokes = false;
  /// Also count the crossings of horizontal lines (acrossProfile).
  bool acrossProfile = false;
};

struct SymbolFeatures
{
  std::array<double, SymbolProfileBins> profile{};
  /// The same for 64 horizontal lines y_b = (2b + 1) / 128 - 0.5 (the
  /// second axis), when asked for (SymbolFeatureOptions::acrossProfile).
  std::array<double, SymbolProfileBins> acrossProfile{};
  double ratio = 1.0; // width / height of the aligned box
  Point2 crossings = Point2::Zero();
  int crossingCount = 0;
  bool hasBase = false;
  /// The frame: centre (the ink's mean), axes (unit, in map coordinates;
  /// `normal` is not always `axis` turned left: each is turned toward its
  /// ink on its own), and map units per unit of the aligned frame.
  Point2 centre = Point2::Zero(), axis = Point2(1, 0), normal = Point2(0, 1);
  double scale = 1.0;
  double length = 0.0; // the fixed part's ink length (map units)
  /// The ink (the strokes at an even spacing) in the aligned frame.
  std::vector<Point2> ink;
};

/// How far the ink of `a` lies from that of `b` and back, in the aligned
/// frames' units: the mean distance from each point to the other's nearest,
/// both ways, least over the four ways of turning the axes (PCA's axes are
/// each turned by which half has more ink, which a symmetric symbol leaves
/// to the pen).
double symbolInkDistance(const SymbolFeatures& a, const SymbolFeatures& b);

/// The features of a fixed part (at least one stroke of two points, and
/// some extent) with an optional base stroke. Throws std::invalid_argument
/// for a fixed part with no length.
SymbolFeatures symbolFeatures(
  const std::vector<Polyline2>& fixedPart, const Polyline2* base, const SymbolFeatureOptions& options = {});

/// A point of the map in the aligned frame of `f`.
Point2 toSymbolFrame(const SymbolFeatures& f, const Point2& p);
}
