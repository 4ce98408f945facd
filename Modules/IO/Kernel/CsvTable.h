// A delimited text table with a header row (the CSV files of GemPy,
// LoopStructural and map2loop): ',' or ';' separated (whichever the header
// uses), optional quotes, an unnamed leading index column allowed. Errors
// are DocumentErrors naming the file, the line and the column.
#pragma once

#include <string>
#include <vector>

namespace geosketch
{
/// `s` without leading and trailing blanks (spaces, tabs, carriage returns).
std::string trimBlanks(const std::string& s);

class CsvTable
{
public:
  /// Reads a file; throws DocumentError when it cannot be read or a row has
  /// the wrong number of fields.
  static CsvTable read(const std::string& path);
  static CsvTable parse(const std::string& text, const std::string& name);

  const std::string& name() const { return Name; }
  std::size_t rows() const { return Rows.size(); }
  /// The index of the first column named one of `names` (case-sensitive
  /// first, then case-insensitive), or -1.
  int column(const std::vector<std::string>& names) const;
  /// The same, throwing DocumentError naming the columns wanted.
  int requireColumn(const std::vector<std::string>& names) const;
  const std::string& text(std::size_t row, int column) const;
  /// A finite number; throws DocumentError naming line and column otherwise.
  double number(std::size_t row, int column) const;
  /// The file's line number of a row (for messages).
  std::size_t line(std::size_t row) const { return Lines.at(row); }
  /// "line N, column \"X\"".
  std::string where(std::size_t row, int column) const;

private:
  std::string Name;
  std::vector<std::string> Header;
  std::vector<std::vector<std::string>> Rows;
  std::vector<std::size_t> Lines;
};
}
