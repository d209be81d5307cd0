// Fields split at commas outside double quotes ("" inside quotes is one quote, as msg_csv writes
// text); numbers with strtod, which also reads msg_csv's nan, inf and -inf.
#include "passid/view/csv_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace passid::view {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

double number(const std::string& field) {
  if (field.empty()) return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  const double x = std::strtod(field.c_str(), &end);
  if (end != field.c_str() + field.size()) {
    if (field == "true") return 1.0;
    if (field == "false") return 0.0;
    return std::numeric_limits<double>::quiet_NaN();
  }
  return x;
}

}  // namespace

CsvTable CsvTable::read(const std::string& path, const std::vector<std::string>& text_columns) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  CsvTable t;
  t.path_ = path;
  std::string line;
  if (!std::getline(in, line) || line.empty()) throw std::runtime_error(path + ": no header line");
  t.header_ = splitCsv(line);
  t.width_ = t.header_.size();
  for (std::size_t c = 0; c < t.width_; ++c) t.index_.emplace(t.header_[c], static_cast<int>(c));
  t.text_index_.assign(t.width_, -1);
  for (const auto& name : text_columns) {
    const int c = t.column(name);
    t.text_index_[c] = static_cast<int>(t.texts_.size());
    t.texts_.emplace_back();
  }
  std::vector<std::string> pending;  // a short line is an error unless it is the last one
  std::size_t pending_line = 0, line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (!pending.empty())
      throw std::runtime_error(path + ":" + std::to_string(pending_line) + ": " +
                               std::to_string(pending.size()) + " fields, the header has " +
                               std::to_string(t.width_));
    if (line.empty()) continue;
    auto fields = splitCsv(line);
    if (fields.size() != t.width_) {
      pending = std::move(fields);
      pending_line = line_no;
      continue;
    }
    for (std::size_t c = 0; c < t.width_; ++c) {
      t.values_.push_back(t.text_index_[c] >= 0 ? std::numeric_limits<double>::quiet_NaN()
                                                : number(fields[c]));
      if (t.text_index_[c] >= 0) t.texts_[t.text_index_[c]].push_back(std::move(fields[c]));
    }
    ++t.rows_;
  }
  t.dropped_last_line_ = !pending.empty();
  return t;
}

bool CsvTable::has(const std::string& column) const {
  return index_.count(column) > 0;
}

int CsvTable::column(const std::string& column) const {
  const auto it = index_.find(column);
  if (it == index_.end()) throw std::runtime_error(path_ + ": no column '" + column + "'");
  return it->second;
}

const std::string& CsvTable::text(std::size_t row, int column) const {
  const int i = text_index_.at(column);
  if (i < 0) throw std::logic_error(path_ + ": column " + header_[column] + " was read as numbers");
  return texts_[i][row];
}

std::size_t CsvTable::lastAtOrBefore(int column, double x) const {
  // binary search over the ascending column
  std::size_t lo = 0, hi = rows_;
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (at(mid, column) <= x)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo == 0 ? rows_ : lo - 1;
}

}  // namespace passid::view
