// The series tree of GeoSketch Studio: the interpretation's series as a
// tree (a series under the one it overlies, across its unconformity), each
// with its rocks youngest first, as a geologic column reads; rocks of a
// series not ordered yet are marked so. Each rock has a tick box: unticked,
// the rock is hidden in the 3D view.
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
  /// The tree of `interpretation`; the rocks in `hidden` unticked.
  void setInterpretation(const MapInterpretation& interpretation, const QSet<QString>& hidden = {});
  /// The rock names in the order shown, series by series (for tests).
  QStringList rocksShown() const;

private:
  bool Filling = false; // (no signals while the tree is made)

Q_SIGNALS:
  /// A rock ticked (shown in the 3D view) or unticked (hidden).
  void rockVisibilityChanged(const QString& rock, bool visible);
};
}
