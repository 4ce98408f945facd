// The series tree of GeoSketch Studio: the interpretation's series as a
// tree (a series under the one it overlies, across its unconformity), each
// with its rocks youngest first, as a geologic column reads; rocks of a
// series not ordered yet are marked so.
#pragma once

#include "MapInterpretation.h"

#include <QTreeWidget>

namespace geosketch::studio
{
class SeriesTree : public QTreeWidget
{
  Q_OBJECT
public:
  explicit SeriesTree(QWidget* parent = nullptr);
  void setInterpretation(const MapInterpretation& interpretation);
  /// The rock names in the order shown, series by series (for tests).
  QStringList rocksShown() const;
};
}
