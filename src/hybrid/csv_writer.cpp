#include "rcbf/hybrid/csv_writer.hpp"

#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>

namespace rcbf::hybrid {

namespace {
void writeText(std::FILE* f, std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) {
    std::fwrite(text.data(), 1, text.size(), f);
    return;
  }
  std::fputc('"', f);
  for (char c : text) {
    if (c == '"') std::fputc('"', f);
    std::fputc(c, f);
  }
  std::fputc('"', f);
}
}  // namespace

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> columns, int flush_every)
    : path_(path), columns_(std::move(columns)), flush_every_(flush_every) {
  if (columns_.empty()) throw std::invalid_argument("CsvWriter(" + path + "): columns: expected at least one");
  std::set<std::string> seen;
  for (const auto& c : columns_)
    if (c.empty() || !seen.insert(c).second)
      throw std::invalid_argument("CsvWriter(" + path + "): column '" + c + "': expected a unique, non-empty name");
  if (flush_every_ < 1) throw std::invalid_argument("CsvWriter(" + path + "): flush_every: expected >= 1");
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::invalid_argument("CsvWriter: cannot open '" + path + "' for writing");
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i) std::fputc(',', file_);
    writeText(file_, columns_[i]);
  }
  std::fputc('\n', file_);
}

CsvWriter::~CsvWriter() {
  if (file_) std::fclose(file_);
}

void CsvWriter::separator() {
  if (cells_ >= static_cast<int>(columns_.size()))
    throw std::invalid_argument("CsvWriter(" + path_ + "): row " + std::to_string(rows_ + 1) + " has more than " +
                                std::to_string(columns_.size()) + " cells");
  if (cells_ > 0) std::fputc(',', file_);
  ++cells_;
}

CsvWriter& CsvWriter::add(double value) {
  separator();
  if (std::isnan(value)) {
    std::fputs("nan", file_);
  } else {
    char buf[32];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
    std::fwrite(buf, 1, static_cast<std::size_t>(end - buf), file_);
  }
  return *this;
}

CsvWriter& CsvWriter::add(const Eigen::Ref<const Eigen::VectorXd>& values) {
  for (Eigen::Index i = 0; i < values.size(); ++i) add(values[i]);
  return *this;
}

CsvWriter& CsvWriter::add(std::string_view text) {
  separator();
  writeText(file_, text);
  return *this;
}

void CsvWriter::endRow() {
  if (cells_ != static_cast<int>(columns_.size()))
    throw std::invalid_argument("CsvWriter(" + path_ + "): row " + std::to_string(rows_ + 1) + " has " +
                                std::to_string(cells_) + " cells, expected " + std::to_string(columns_.size()));
  std::fputc('\n', file_);
  cells_ = 0;
  if (++rows_ % flush_every_ == 0) std::fflush(file_);
}

void CsvWriter::flush() { std::fflush(file_); }

}  // namespace rcbf::hybrid
