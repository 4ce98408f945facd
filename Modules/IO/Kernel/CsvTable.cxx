#include "CsvTable.h"

#include "DocumentError.h"
#include "TextFile.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace geosketch
{
std::string trimBlanks(const std::string& s)
{
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b])))
    ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1])))
    --e;
  return s.substr(b, e - b);
}

namespace
{

std::vector<std::string> split(const std::string& line, char delimiter)
{
  std::vector<std::string> out;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i)
  {
    const char c = line[i];
    if (quoted)
    {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
      {
        field += '"';
        ++i;
      }
      else if (c == '"')
        quoted = false;
      else
        field += c;
    }
    else if (c == '"')
      quoted = true;
    else if (c == delimiter)
    {
      out.push_back(trimBlanks(field));
      field.clear();
    }
    else
      field += c;
  }
  out.push_back(trimBlanks(field));
  return out;
}

std::string lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}
}

CsvTable CsvTable::read(const std::string& path)
{
  std::string text;
  try
  {
    text = readTextFile(path);
  }
  catch (const DocumentError&)
  {
    throw;
  }
  catch (const std::exception& e)
  {
    throw DocumentError(path, "", e.what());
  }
  return parse(text, path);
}

CsvTable CsvTable::parse(const std::string& text, const std::string& name)
{
  CsvTable t;
  t.Name = name;
  std::size_t lineNumber = 0, pos = 0;
  char delimiter = ',';
  bool header = true;
  while (pos <= text.size())
  {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos)
      end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++lineNumber;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (lineNumber == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0)
      line.erase(0, 3); // UTF-8 byte order mark
    if (trimBlanks(line).empty())
    {
      if (end == text.size())
        break;
      continue;
    }
    if (header)
    {
      const auto commas = std::count(line.begin(), line.end(), ',');
      const auto semicolons = std::count(line.begin(), line.end(), ';');
      delimiter = semicolons > commas ? ';' : ',';
      t.Header = split(line, delimiter);
      header = false;
      continue;
    }
    std::vector<std::string> fields = split(line, delimiter);
    if (fields.size() != t.Header.size())
      throw DocumentError(name, "line " + std::to_string(lineNumber),
        "expected " + std::to_string(t.Header.size()) + " fields as in the header, found " +
          std::to_string(fields.size()));
    t.Rows.push_back(std::move(fields));
    t.Lines.push_back(lineNumber);
    if (end == text.size())
      break;
  }
  if (header)
    throw DocumentError(name, "", "the table is empty (no header row)");
  return t;
}

int CsvTable::column(const std::vector<std::string>& names) const
{
  for (const auto& n : names)
    for (std::size_t c = 0; c < Header.size(); ++c)
      if (Header[c] == n)
        return static_cast<int>(c);
  for (const auto& n : names)
    for (std::size_t c = 0; c < Header.size(); ++c)
      if (lower(Header[c]) == lower(n))
        return static_cast<int>(c);
  return -1;
}

int CsvTable::requireColumn(const std::vector<std::string>& names) const
{
  const int c = column(names);
  if (c < 0)
  {
    std::string wanted;
    for (const auto& n : names)
      wanted += (wanted.empty() ? "\"" : " or \"") + n + "\"";
    throw DocumentError(Name, "line 1", "no column " + wanted + " in the header");
  }
  return c;
}

const std::string& CsvTable::text(std::size_t row, int column) const
{
  return Rows.at(row).at(static_cast<std::size_t>(column));
}

std::string CsvTable::where(std::size_t row, int column) const
{
  return "line " + std::to_string(Lines.at(row)) + ", column \"" +
    Header.at(static_cast<std::size_t>(column)) + "\"";
}

double CsvTable::number(std::size_t row, int column) const
{
  const std::string& s = text(row, column);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v))
    throw DocumentError(Name, where(row, column), "expected a number, found \"" + s + "\"");
  return v;
}
}
