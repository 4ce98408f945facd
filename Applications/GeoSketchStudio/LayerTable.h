// The layers of a section in GeoSketch Studio, top layer first: each with
// its colour (a swatch: click to choose), its rock pattern (lithology.md;
// "(none)": plain, its top coloured by height on the block) and its
// opacity. A change is handed on as the layer's new look; the table shows
// the document's looks again when the sketch changes.
#pragma once

#include "SectionDocument.h"

#include <QTableWidget>

#include <vector>

namespace geosketch::studio
{
class LayerTable : public QTableWidget
{
  Q_OBJECT
public:
  explicit LayerTable(QWidget* parent = nullptr);

  /// Shows `count` layers with the document's looks (`layers`, defaults
  /// past its end; colours without one shown as `shownColors`, bottom-up).
  void setLayers(int count, const std::vector<SectionLayer>& layers, const std::vector<QColor>& shownColors);
  /// The row of layer `layer` (counted bottom-up), and back.
  int rowOf(int layer) const { return Count - 1 - layer; }
  int layerOf(int row) const { return Count - 1 - row; }
  /// Sets layer `layer`'s look as the user does with the table's controls.
  void chooseLook(int layer, const SectionLayer& look);

Q_SIGNALS:
  void layerChanged(int layer, const geosketch::SectionLayer& look);

private:
  void chooseColor(int layer);

  int Count = 0;
  std::vector<SectionLayer> Looks; // bottom-up
  bool Filling = false;            // (the controls set from the document: no change)
};
}
