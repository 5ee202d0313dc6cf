#pragma once
/// \file
/// \brief CSV time series, flushed every row so a killed run keeps its data.
#include <cstdio>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace sphdem::io {

/// \brief Writes a header line, then one flushed row per call.
class CsvWriter {
 public:
  CsvWriter(const std::string& path, const std::vector<std::string>& columns) : columns_(columns.size()) {
    file_ = std::fopen(path.c_str(), "w");
    if (!file_) throw std::runtime_error("cannot open " + path + " for writing");
    for (std::size_t i = 0; i < columns.size(); ++i) std::fprintf(file_, "%s%s", i ? "," : "", columns[i].c_str());
    std::fprintf(file_, "\n");
    std::fflush(file_);
  }
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  ~CsvWriter() {
    if (file_) std::fclose(file_);
  }

  void row(const std::vector<double>& values) {
    if (values.size() != columns_)
      throw std::logic_error("CsvWriter::row: " + std::to_string(values.size()) + " values for " +
                             std::to_string(columns_) + " columns");
    for (std::size_t i = 0; i < values.size(); ++i) std::fprintf(file_, "%s%.9g", i ? "," : "", values[i]);
    std::fprintf(file_, "\n");
    std::fflush(file_);
  }

  /// A row of cells already formatted (text columns, or a number format of one's own).
  void row_text(const std::vector<std::string>& cells) {
    if (cells.size() != columns_)
      throw std::logic_error("CsvWriter::row_text: " + std::to_string(cells.size()) + " cells for " +
                             std::to_string(columns_) + " columns");
    for (std::size_t i = 0; i < cells.size(); ++i) std::fprintf(file_, "%s%s", i ? "," : "", cells[i].c_str());
    std::fprintf(file_, "\n");
    std::fflush(file_);
  }

 private:
  std::FILE* file_ = nullptr;
  std::size_t columns_;
};

/// `value` printed with the printf format `fmt` (one number conversion, e.g. "%.3f").
inline std::string format_number(const char* fmt, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, value);
  return buf;
}

}  // namespace sphdem::io
