// A run folder's topic CSV file (header of column names, one sample per line) read into memory:
// numbers as doubles, the asked text columns as strings.
#pragma once

#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

namespace passid::view {

class CsvTable {
 public:
  /// Raises std::runtime_error naming the file (and line, column) when it cannot be read, has no
  /// header, or a line has another number of fields than the header. A last line cut short (a run
  /// that was killed while writing) is left out and counted in droppedLastLine().
  static CsvTable read(const std::string& path, const std::vector<std::string>& text_columns = {});

  const std::string& path() const { return path_; }
  std::size_t rows() const { return rows_; }
  bool has(const std::string& column) const;
  /// The column's index (hashed: playback looks columns up by name); raises std::runtime_error
  /// naming the file and the column.
  int column(const std::string& column) const;
  /// A number (NaN where the field was not a number).
  double at(std::size_t row, int column) const { return values_[row * width_ + column]; }
  const std::string& text(std::size_t row, int column) const;
  /// The last row whose value in `column` (ascending, e.g. t) is <= x; rows() when none.
  std::size_t lastAtOrBefore(int column, double x) const;
  bool droppedLastLine() const { return dropped_last_line_; }

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::unordered_map<std::string, int> index_;  // column name -> index
  std::size_t width_ = 0, rows_ = 0;
  std::vector<double> values_;
  std::vector<int> text_index_;  // per column: index into texts_ or -1
  std::vector<std::vector<std::string>> texts_;
  bool dropped_last_line_ = false;
};

}  // namespace passid::view
