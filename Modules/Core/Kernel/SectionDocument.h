// The `geosketch-section/1` document (../shared/spec/section-sketch.md).
#pragma once

#include "Geometry2.h"

#include <optional>
#include <string>
#include <vector>

namespace geosketch
{
struct SectionFrame
{
  double width = 0.0;
  double height = 0.0;
  double depth = 0.0;
};

struct SectionLayer
{
  std::optional<std::string> pattern;
  std::optional<std::string> color;
  double opacity = 1.0;
};

enum class SectionOp
{
  Boundary,
  Redraw,
  Fold,
  Fault,
  Texture,
  Draw
};

enum class DrawView
{
  Top,
  Front,
  Side
};

const char* sectionOpName(SectionOp op);
const char* drawViewName(DrawView view);

struct SectionStroke
{
  SectionOp op = SectionOp::Boundary;
  Polyline2 points;              // all but texture
  int boundary = -1;             // redraw
  std::vector<int> boundaries;   // fold; empty = all
  bool allBoundaries = true;     // fold without "boundaries"
  Point2 forceFrom = Point2::Zero(), forceTo = Point2::Zero(); // fault
  int layer = -1;                // texture
  std::vector<Polyline2> guides; // texture: one or two
  DrawView view = DrawView::Top; // draw
  std::string color = "#000000"; // draw
  double width = 1.0;            // draw
};

struct SectionDocument
{
  SectionFrame section;
  std::vector<SectionLayer> layers;
  std::vector<SectionStroke> strokes;
};

SectionDocument parseSectionDocument(
  const std::string& text, const std::string& name, std::vector<std::string>* warnings = nullptr);
SectionDocument readSectionDocument(
  const std::string& path, std::vector<std::string>* warnings = nullptr);
std::string formatSectionDocument(const SectionDocument& document);
void writeSectionDocument(const SectionDocument& document, const std::string& path);
}
