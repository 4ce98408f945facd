// The series tree of GeoSketch Studio: the interpretation's series as a
// tree (a series under the one it overlies, across its unconformity), each
// with its rocks youngest first, as a geologic column reads; rocks of a
// series not ordered yet are marked so. Each rock has a tick box: unticked,
// the rock is hidden in the 3D view. A rock dragged to another place (above
// or below another rock, or onto a series: its youngest) asks for the
// stratigraphic column that puts it there (map-sketch.md "column"), which
// the session takes or refuses by the rules.
#pragma once

#include "MapInterpretation.h"

#include <QSet>
#include <QTreeWidget>

namespace geosketch::studio
{
class SeriesTree : public QTreeWidget
{
  Q_OBJECT
public:
  explicit SeriesTree(QWidget* parent = nullptr);
  /// The tree of `interpretation`; the rocks in `hidden` unticked; the
  /// series named as `column` (the document's) names them.
  void setInterpretation(const MapInterpretation& interpretation, const QSet<QString>& hidden = {},
    const std::vector<ColumnSeries>& column = {});
  /// Moves `rock` into series `series` (an interpretation id) at `place`
  /// (0: the youngest, as the tree shows it): asks for the column that
  /// says so (what dropping a dragged rock there does).
  void moveRock(const QString& rock, int series, int place);
  /// The tree item of series `series`, of rock `rock` (null: none).
  QTreeWidgetItem* seriesItem(int series) const;
  QTreeWidgetItem* rockItem(const QString& rock) const;
  /// The rock names in the order shown, series by series (for tests).
  QStringList rocksShown() const;

protected:
  void dropEvent(QDropEvent* event) override;

private:
  bool Filling = false; // (no signals while the tree is made)
  std::vector<SeriesOutcome> Series;
  std::vector<ColumnSeries> Column;

Q_SIGNALS:
  /// A rock ticked (shown in the 3D view) or unticked (hidden).
  void rockVisibilityChanged(const QString& rock, bool visible);
  /// The column a rock moved to another place asks for.
  void columnRequested(const std::vector<geosketch::ColumnSeries>& column);
};
}
