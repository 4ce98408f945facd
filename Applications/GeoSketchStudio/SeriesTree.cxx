#include "SeriesTree.h"

#include <QDropEvent>
#include <QHeaderView>
#include <QTreeWidgetItemIterator>

#include <algorithm>

#include <functional>
#include <map>

namespace geosketch::studio
{
SeriesTree::SeriesTree(QWidget* parent)
  : QTreeWidget(parent)
{
  setColumnCount(2);
  setHeaderLabels({ tr("Series and rocks"), tr("Age") });
  header()->setStretchLastSection(true);
  header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  // (Rocks dragged within the tree; the drop asks for a column, and the
  // tree is made again from the interpretation that follows.)
  setSelectionMode(QAbstractItemView::SingleSelection);
  setDragEnabled(true);
  setAcceptDrops(true);
  setDropIndicatorShown(true);
  // (DragDrop, not InternalMove, which takes only drags whose source Qt
  // knows: dropEvent takes only this tree's own, and events sent by tests.)
  setDragDropMode(QAbstractItemView::DragDrop);
  setDefaultDropAction(Qt::MoveAction);
  connect(this, &QTreeWidget::itemChanged, this,
    [this](QTreeWidgetItem* item, int column)
    {
      if (column == 0 && item->data(0, Qt::UserRole).isValid() && !Filling)
        Q_EMIT rockVisibilityChanged(item->data(0, Qt::UserRole).toString(), item->checkState(0) == Qt::Checked);
    });
}

void SeriesTree::setInterpretation(
  const MapInterpretation& interpretation, const QSet<QString>& hidden, const std::vector<ColumnSeries>& column)
{
  Filling = true;
  clear();
  Series = interpretation.series;
  Column = column;
  std::map<int, const SeriesOutcome*> byId;
  for (const SeriesOutcome& s : interpretation.series)
    byId[s.id] = &s;
  std::function<void(const SeriesOutcome&, QTreeWidgetItem*)> add = [&](const SeriesOutcome& s, QTreeWidgetItem* parent)
  {
    QString title = tr("Series %1").arg(s.id);
    if (s.unconformity)
      title += tr(" (above the unconformity of stroke %1)").arg(*s.unconformity);
    auto* item = parent ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(this);
    item->setText(0, title);
    item->setData(0, Qt::UserRole + 1, s.id);
    item->setFlags((item->flags() | Qt::ItemIsDropEnabled) & ~Qt::ItemIsDragEnabled);
    item->setText(1, s.ordered ? tr("ordered") : tr("not ordered"));
    if (!s.message.empty())
      item->setToolTip(0, QString::fromStdString(s.message));
    // Youngest at the top, as a column reads.
    for (auto it = s.rocks.rbegin(); it != s.rocks.rend(); ++it)
    {
      auto* rock = new QTreeWidgetItem(item);
      rock->setText(0, QString::fromStdString(*it));
      rock->setData(0, Qt::UserRole, QString::fromStdString(*it));
      rock->setFlags(rock->flags() | Qt::ItemIsUserCheckable | Qt::ItemIsDragEnabled | Qt::ItemIsDropEnabled);
      rock->setCheckState(0, hidden.contains(QString::fromStdString(*it)) ? Qt::Unchecked : Qt::Checked);
      rock->setToolTip(0, tr("Untick to hide the rock in the 3D view; drag it to another place in the age order"));
      if (s.ordered)
        rock->setText(1, QString::number(static_cast<int>(s.rocks.rend() - it) - 1));
    }
    item->setExpanded(true);
    // The series that overlie this one, beneath it in the tree.
    for (const SeriesOutcome& child : interpretation.series)
      if (child.parent && *child.parent == s.id)
        add(child, item);
  };
  for (const SeriesOutcome& s : interpretation.series)
    if (!s.parent || !byId.count(*s.parent))
      add(s, nullptr);
  expandAll();
  Filling = false;
}

QStringList SeriesTree::rocksShown() const
{
  QStringList names;
  std::function<void(QTreeWidgetItem*)> walk = [&](QTreeWidgetItem* item)
  {
    for (int i = 0; i < item->childCount(); ++i)
    {
      QTreeWidgetItem* c = item->child(i);
      if (c->data(0, Qt::UserRole).isValid())
        names << c->data(0, Qt::UserRole).toString();
      walk(c);
    }
  };
  for (int i = 0; i < topLevelItemCount(); ++i)
    walk(topLevelItem(i));
  return names;
}

QTreeWidgetItem* SeriesTree::seriesItem(int series) const
{
  for (QTreeWidgetItemIterator it(const_cast<SeriesTree*>(this)); *it; ++it)
    if ((*it)->data(0, Qt::UserRole + 1).isValid() && (*it)->data(0, Qt::UserRole + 1).toInt() == series)
      return *it;
  return nullptr;
}

QTreeWidgetItem* SeriesTree::rockItem(const QString& rock) const
{
  for (QTreeWidgetItemIterator it(const_cast<SeriesTree*>(this)); *it; ++it)
    if ((*it)->data(0, Qt::UserRole).isValid() && (*it)->data(0, Qt::UserRole).toString() == rock)
      return *it;
  return nullptr;
}

void SeriesTree::dropEvent(QDropEvent* event)
{
  // What is dragged is the rock picked (the tree's current item); where it
  // goes: above or below the rock it is dropped on, or the youngest of the
  // series it is dropped on.
  QTreeWidgetItem* dragged = currentItem();
  QTreeWidgetItem* target = itemAt(event->pos());
  event->setDropAction(Qt::IgnoreAction);
  event->accept(); // (the tree does not move items itself)
  if ((event->source() && event->source() != this) || !dragged || !target || !dragged->data(0, Qt::UserRole).isValid() || dragged == target)
    return;
  const QString rock = dragged->data(0, Qt::UserRole).toString();
  if (target->data(0, Qt::UserRole + 1).isValid())
    return moveRock(rock, target->data(0, Qt::UserRole + 1).toInt(), 0);
  QTreeWidgetItem* series = target->parent();
  if (!series || !series->data(0, Qt::UserRole + 1).isValid())
    return;
  // (The place among the series' rocks as shown, the dragged one left out.)
  int place = 0;
  for (int i = 0; i < series->childCount(); ++i)
  {
    QTreeWidgetItem* c = series->child(i);
    if (c == target)
      break;
    if (c->data(0, Qt::UserRole).isValid() && c != dragged)
      ++place;
  }
  // (Below the rock when dropped on its lower half.)
  if (event->pos().y() > visualItemRect(target).center().y())
    ++place;
  moveRock(rock, series->data(0, Qt::UserRole + 1).toInt(), place);
}

void SeriesTree::moveRock(const QString& rock, int series, int place)
{
  const std::string name = rock.toStdString();
  // Each series as a column entry, named as the document's column names it
  // (the entry holding its rocks), else by its id.
  std::vector<ColumnSeries> column;
  std::map<int, std::string> names;
  for (const SeriesOutcome& s : Series)
  {
    std::string title = "Series " + std::to_string(s.id);
    for (const ColumnSeries& c : Column)
      if (!s.rocks.empty() && std::find(c.rocks.begin(), c.rocks.end(), s.rocks.front()) != c.rocks.end())
        title = c.series;
    names[s.id] = title;
  }
  bool found = false, into = false;
  for (const SeriesOutcome& s : Series)
  {
    ColumnSeries entry;
    entry.series = names[s.id];
    if (s.parent && names.count(*s.parent))
      entry.overlies = names[*s.parent];
    for (const std::string& r : s.rocks)
      if (r != name)
        entry.rocks.push_back(r);
      else
        found = true;
    if (s.id == series)
    {
      // (Shown youngest first: place k from the top is k from the end.)
      const int k = std::clamp(place, 0, static_cast<int>(entry.rocks.size()));
      entry.rocks.insert(entry.rocks.end() - k, name);
      into = true;
    }
    column.push_back(std::move(entry));
  }
  if (!found || !into)
    return;
  // (A rock dropped back where it was, under a column already there: no change.)
  bool same = !Column.empty();
  for (std::size_t k = 0; same && k < Series.size(); ++k)
    same = column[k].rocks == Series[k].rocks;
  if (!same)
    Q_EMIT columnRequested(column);
}
}
