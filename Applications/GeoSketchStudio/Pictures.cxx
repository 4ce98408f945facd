#include "Pictures.h"

#include <QFile>
#include <QFileDialog>
#include <QInputDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QStringList>
#include <QWidget>

namespace geosketch::studio
{
bool writePng(const QImage& image, const std::string& path)
{
  const QString target = QString::fromStdString(path);
  const QString temporary = target + ".part.png";
  if (image.isNull() || !image.save(temporary, "PNG"))
  {
    QFile::remove(temporary);
    return false;
  }
  QFile::remove(target);
  return QFile::rename(temporary, target);
}

std::optional<TracingPicture> askTracingPicture(QWidget* parent, const Box2& b, const QString& plane)
{
  const QString path = QFileDialog::getOpenFileName(
    parent, QObject::tr("A picture to trace over"), QString(), QObject::tr("Pictures (*.png *.jpg *.jpeg *.tif *.tiff *.bmp)"));
  if (path.isEmpty())
    return std::nullopt;
  bool ok = false;
  const QString text = QInputDialog::getText(parent, QObject::tr("Extent"),
    QObject::tr("The picture's extent in %1 coordinates: xmin, ymin, xmax, ymax").arg(plane), QLineEdit::Normal,
    QString("%1, %2, %3, %4").arg(b.xmin, 0, 'g', 12).arg(b.ymin, 0, 'g', 12).arg(b.xmax, 0, 'g', 12).arg(b.ymax, 0, 'g', 12),
    &ok);
  if (!ok)
    return std::nullopt;
  const QStringList parts = text.split(',');
  bool good = parts.size() == 4;
  double v[4] = { 0, 0, 0, 0 };
  for (int i = 0; good && i < 4; ++i)
    v[i] = parts[i].trimmed().toDouble(&good);
  if (!good || !(v[2] > v[0] && v[3] > v[1]))
  {
    QMessageBox::warning(parent, QObject::tr("Extent"), QObject::tr("The extent must be four numbers, xmin < xmax and ymin < ymax"));
    return std::nullopt;
  }
  TracingPicture picture;
  picture.path = path.toStdString();
  picture.extent = Box2{ v[0], v[1], v[2], v[3] };
  if (!picture.image.load(path))
  {
    QMessageBox::warning(parent, QObject::tr("Background"), QObject::tr("%1 cannot be read as a picture").arg(path));
    return std::nullopt;
  }
  return picture;
}
}
