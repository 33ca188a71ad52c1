// Atomic CSV output: a table written to a temporary name, then renamed into place.
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace iksph::io {

/// Writes `text` to `path` atomically: to "<path>.tmp" first,
/// then renamed, so a reader never sees a half-written file. Throws
/// std::runtime_error naming the path on failure (and removes the temporary).
inline void write_file_atomic(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot open '" + tmp.string() + "' for writing");
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(tmp);
      throw std::runtime_error("cannot write '" + tmp.string() + "'");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw std::runtime_error("cannot rename '" + tmp.string() + "' to '" + path.string() +
                             "': " + ec.message());
  }
}

/// A CSV table of numbers with a header row, written atomically.
class csv_table {
 public:
  explicit csv_table(std::vector<std::string> columns) : columns_(std::move(columns)) {}

  /// Appends one row; throws std::invalid_argument if its length differs from the header.
  void add_row(const std::vector<double>& row) {
    if (row.size() != columns_.size())
      throw std::invalid_argument("csv_table: row has " + std::to_string(row.size()) +
                                  " values, header has " + std::to_string(columns_.size()));
    rows_.push_back(row);
  }

  [[nodiscard]] std::string str() const {
    std::ostringstream s;
    s << std::setprecision(std::numeric_limits<double>::max_digits10);
    for (std::size_t c = 0; c < columns_.size(); ++c) s << (c ? "," : "") << columns_[c];
    s << '\n';
    for (const auto& r : rows_) {
      for (std::size_t c = 0; c < r.size(); ++c) s << (c ? "," : "") << r[c];
      s << '\n';
    }
    return s.str();
  }

  void write(const std::filesystem::path& path) const { write_file_atomic(path, str()); }
  [[nodiscard]] std::size_t size() const noexcept { return rows_.size(); }

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace iksph::io
