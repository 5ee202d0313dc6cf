#pragma once
/// \file
/// \brief CSV time series, flushed every row so a killed run keeps its data.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

namespace sphdem::io {

/// \brief Writes a header line, then one flushed row per call.
class CsvWriter {
 public:
  CsvWriter(const std::string& path, const std::vector<std::string>& columns) : columns_(columns.size()) {
    file_ = std::fopen(path.c_str(), "w");
    if (!file_) throw std::runtime_error("cannot open " + path + " for writing: " + std::strerror(errno));
    path_ = path;
    for (std::size_t i = 0; i < columns.size(); ++i) std::fprintf(file_, "%s%s", i ? "," : "", columns[i].c_str());
    std::fprintf(file_, "\n");
    flush();
  }
  /// Continues `path` from a checkpoint: the file is cut back to the `bytes` it held then
  /// (the rows a killed run wrote later are written again), and rows append.
  CsvWriter(const std::string& path, const std::vector<std::string>& columns, long bytes) : columns_(columns.size()) {
    file_ = std::fopen(path.c_str(), "r+");
    if (!file_) throw std::runtime_error("cannot continue " + path + " from the checkpoint: " + std::strerror(errno));
    path_ = path;
    std::fseek(file_, 0, SEEK_END);
    const long have = std::ftell(file_);
    if (have < bytes)
      throw std::runtime_error("cannot continue " + path + " from the checkpoint: it holds " + std::to_string(have) +
                               " bytes, the checkpoint says " + std::to_string(bytes) + " (changed since?)");
    if (::ftruncate(::fileno(file_), bytes) != 0 || std::fseek(file_, bytes, SEEK_SET) != 0)
      throw std::runtime_error("cannot continue " + path + " from the checkpoint: " + std::strerror(errno));
    good_ = bytes;
  }
  /// Bytes written so far (all flushed): what a checkpoint records.
  long bytes() const { return good_; }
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
    flush();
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
  // A row that did not reach the file (disk full) stops the run; the part of it that did is
  // cut off, so the file ends with the last complete row.
  void flush() {
    if (std::fflush(file_) != 0 || std::ferror(file_)) {
      const int err = errno;
      if (::ftruncate(::fileno(file_), good_) != 0) {}  // best effort
      throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(err) + " (disk full?)");
    }
    good_ = std::ftell(file_);
  }
  long good_ = 0;
  std::string path_;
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
