#include "SeriesTree.h"

#include <QHeaderView>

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
  connect(this, &QTreeWidget::itemChanged, this,
    [this](QTreeWidgetItem* item, int column)
    {
      if (column == 0 && item->data(0, Qt::UserRole).isValid() && !Filling)
        Q_EMIT rockVisibilityChanged(item->data(0, Qt::UserRole).toString(), item->checkState(0) == Qt::Checked);
    });
}

void SeriesTree::setInterpretation(const MapInterpretation& interpretation, const QSet<QString>& hidden)
{
  Filling = true;
  clear();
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
    item->setText(1, s.ordered ? tr("ordered") : tr("not ordered"));
    if (!s.message.empty())
      item->setToolTip(0, QString::fromStdString(s.message));
    // Youngest at the top, as a column reads.
    for (auto it = s.rocks.rbegin(); it != s.rocks.rend(); ++it)
    {
      auto* rock = new QTreeWidgetItem(item);
      rock->setText(0, QString::fromStdString(*it));
      rock->setData(0, Qt::UserRole, QString::fromStdString(*it));
      rock->setFlags(rock->flags() | Qt::ItemIsUserCheckable);
      rock->setCheckState(0, hidden.contains(QString::fromStdString(*it)) ? Qt::Unchecked : Qt::Checked);
      rock->setToolTip(0, tr("Untick to hide the rock in the 3D view"));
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
}
