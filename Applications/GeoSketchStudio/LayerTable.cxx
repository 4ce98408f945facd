#include "LayerTable.h"

#include "Lithology.h"

#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHeaderView>
#include <QPushButton>

namespace geosketch::studio
{
LayerTable::LayerTable(QWidget* parent)
  : QTableWidget(parent)
{
  setColumnCount(4);
  setHorizontalHeaderLabels({ tr("Layer"), tr("Colour"), tr("Pattern"), tr("Opacity") });
  horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  verticalHeader()->hide();
  setSelectionMode(QAbstractItemView::NoSelection);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
}

void LayerTable::setLayers(int count, const std::vector<SectionLayer>& layers, const std::vector<QColor>& shownColors)
{
  Filling = true;
  Count = count;
  Looks.assign(static_cast<std::size_t>(count), SectionLayer{});
  for (int k = 0; k < count && k < static_cast<int>(layers.size()); ++k)
    Looks[static_cast<std::size_t>(k)] = layers[static_cast<std::size_t>(k)];
  setRowCount(count);
  for (int k = 0; k < count; ++k)
  {
    const int row = rowOf(k);
    const SectionLayer& look = Looks[static_cast<std::size_t>(k)];
    auto* name = new QTableWidgetItem(k == count - 1 && count > 1 ? tr("%1 (top)").arg(k) : k == 0 ? tr("0 (bottom)") : QString::number(k));
    setItem(row, 0, name);

    auto* swatch = new QPushButton;
    const QColor shown = k < static_cast<int>(shownColors.size()) ? shownColors[static_cast<std::size_t>(k)] : QColor(Qt::gray);
    swatch->setStyleSheet(QString("background-color: %1").arg(shown.name()));
    swatch->setToolTip(look.color ? tr("Colour %1 (click to change)").arg(QString::fromStdString(*look.color))
                                  : tr("The pattern's colour (click to choose one)"));
    connect(swatch, &QPushButton::clicked, this, [this, k] { chooseColor(k); });
    setCellWidget(row, 1, swatch);

    auto* pattern = new QComboBox;
    pattern->addItem(tr("(none)"));
    for (const std::string& n : lithologyNames())
      pattern->addItem(QString::fromStdString(n));
    if (look.pattern)
      pattern->setCurrentText(QString::fromStdString(*look.pattern));
    connect(pattern, &QComboBox::currentTextChanged, this,
      [this, k, pattern](const QString&)
      {
        if (Filling)
          return;
        SectionLayer next = Looks[static_cast<std::size_t>(k)];
        if (pattern->currentIndex() == 0)
          next.pattern.reset();
        else
          next.pattern = pattern->currentText().toStdString();
        Q_EMIT layerChanged(k, next);
      });
    setCellWidget(row, 2, pattern);

    auto* opacity = new QDoubleSpinBox;
    opacity->setRange(0.0, 1.0);
    opacity->setSingleStep(0.1);
    opacity->setDecimals(2);
    opacity->setValue(look.opacity);
    connect(opacity, &QDoubleSpinBox::editingFinished, this,
      [this, k, opacity]
      {
        if (Filling || opacity->value() == Looks[static_cast<std::size_t>(k)].opacity)
          return;
        SectionLayer next = Looks[static_cast<std::size_t>(k)];
        next.opacity = opacity->value();
        Q_EMIT layerChanged(k, next);
      });
    setCellWidget(row, 3, opacity);
  }
  Filling = false;
}

void LayerTable::chooseColor(int layer)
{
  if (layer < 0 || layer >= Count)
    return;
  const SectionLayer& look = Looks[static_cast<std::size_t>(layer)];
  const QColor start = look.color ? QColor(QString::fromStdString(*look.color)) : QColor(Qt::white);
  const QColor chosen = QColorDialog::getColor(start, this, tr("The colour of layer %1").arg(layer));
  if (!chosen.isValid())
    return;
  SectionLayer next = look;
  next.color = chosen.name().toStdString(); // (#rrggbb)
  Q_EMIT layerChanged(layer, next);
}

void LayerTable::chooseLook(int layer, const SectionLayer& look)
{
  if (layer >= 0 && layer < Count)
    Q_EMIT layerChanged(layer, look);
}
}
