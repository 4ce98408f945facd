#include "Autosave.h"

#include "MapDocumentIO.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

#include <exception>

namespace geosketch::studio
{
namespace
{
void makeFolderOf(const std::string& path)
{
  QDir().mkpath(QFileInfo(QString::fromStdString(path)).absolutePath());
}

/// The autosave of a document read with `read`, compared by `format`.
template <class Document, class Read, class Format>
std::optional<Document> recover(const std::string& path, const Document& onDisk, Read read, Format format)
{
  if (!QFileInfo::exists(QString::fromStdString(path)))
    return std::nullopt;
  try
  {
    Document saved = read(path);
    if (format(saved) == format(onDisk))
      return std::nullopt; // (nothing unsaved)
    return saved;
  }
  catch (const std::exception&)
  {
    return std::nullopt; // (a file that does not read: nothing to recover)
  }
}
}

std::string autosavePath(const std::string& documentPath, bool section)
{
  const QString folder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/autosave";
  QString name = section ? "untitled-section" : "untitled";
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
  makeFolderOf(path);
  writeMapDocument(document, path);
}

void autosave(const SectionDocument& document, const std::string& documentPath)
{
  const std::string path = autosavePath(documentPath, true);
  makeFolderOf(path);
  writeSectionDocument(document, path);
}

std::optional<MapDocument> recoverAutosave(const std::string& documentPath, const MapDocument& onDisk)
{
  return recover(autosavePath(documentPath), onDisk, [](const std::string& p) { return readMapDocument(p); },
    [](const MapDocument& d) { return formatMapDocument(d); });
}

std::optional<SectionDocument> recoverAutosave(const std::string& documentPath, const SectionDocument& onDisk)
{
  return recover(autosavePath(documentPath, true), onDisk,
    [](const std::string& p) { return readSectionDocument(p); },
    [](const SectionDocument& d) { return formatSectionDocument(d); });
}

void discardAutosave(const std::string& documentPath, bool section)
{
  QFile::remove(QString::fromStdString(autosavePath(documentPath, section)));
}
}
