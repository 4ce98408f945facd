#include "Autosave.h"

#include "MapDocumentIO.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

#include <exception>

namespace geosketch::studio
{
std::string autosavePath(const std::string& documentPath)
{
  const QString folder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/autosave";
  QString name = "untitled";
  if (!documentPath.empty())
  {
    const QString absolute = QFileInfo(QString::fromStdString(documentPath)).absoluteFilePath();
    name = QFileInfo(absolute).completeBaseName() + "-" +
      QString(QCryptographicHash::hash(absolute.toUtf8(), QCryptographicHash::Sha1).toHex().left(12));
  }
  return (folder + "/" + name + ".json").toStdString();
}

void autosave(const MapDocument& document, const std::string& documentPath)
{
  const std::string path = autosavePath(documentPath);
  QDir().mkpath(QFileInfo(QString::fromStdString(path)).absolutePath());
  writeMapDocument(document, path);
}

std::optional<MapDocument> recoverAutosave(const std::string& documentPath, const MapDocument& onDisk)
{
  const std::string path = autosavePath(documentPath);
  if (!QFileInfo::exists(QString::fromStdString(path)))
    return std::nullopt;
  try
  {
    MapDocument saved = readMapDocument(path);
    if (formatMapDocument(saved) == formatMapDocument(onDisk))
      return std::nullopt; // (nothing unsaved)
    return saved;
  }
  catch (const std::exception&)
  {
    return std::nullopt; // (a file that does not read: nothing to recover)
  }
}

void discardAutosave(const std::string& documentPath)
{
  QFile::remove(QString::fromStdString(autosavePath(documentPath)));
}
}
