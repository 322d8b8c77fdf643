#pragma once
// A CSV file with named columns, written row by row as the data comes (buffered, flushed every
// `flush_every` rows, on flush() and on destruction). Numbers are written in shortest round-trip form.
#include <Eigen/Dense>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace rcbf::hybrid {

class CsvWriter {
 public:
  // Creates (truncates) `path` and writes the header. Throws std::invalid_argument if the file cannot be
  // opened or `columns` is empty or has a duplicate name.
  CsvWriter(const std::string& path, std::vector<std::string> columns, int flush_every = 256);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // Appends cells to the current row.
  CsvWriter& add(double value);
  CsvWriter& add(const Eigen::Ref<const Eigen::VectorXd>& values);
  CsvWriter& add(std::string_view text);  // quoted if it holds a comma, quote or newline
  // Ends the row; throws std::invalid_argument if it does not have exactly columns().size() cells.
  void endRow();

  void flush();
  const std::vector<std::string>& columns() const { return columns_; }
  long rows() const { return rows_; }

 private:
  void separator();
  std::FILE* file_ = nullptr;
  std::string path_;
  std::vector<std::string> columns_;
  int flush_every_;
  int cells_ = 0;
  long rows_ = 0;
};

}  // namespace rcbf::hybrid
