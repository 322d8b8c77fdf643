// CsvWriter: header, exact round trip of numbers, quoting, row-length checks.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "rcbf/hybrid/csv_writer.hpp"

namespace rcbf::hybrid {
namespace {

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(HybridCsv, WritesHeaderRowsAndRoundTrips) {
  const std::string path = std::string(RCBF_BINARY_DIR) + "/test_hybrid_csv.csv";
  const double third = 1.0 / 3.0, tiny = 1.2345678901234567e-300;
  {
    CsvWriter w(path, {"t", "x0", "x1", "note"});
    w.add(0.0).add(Eigen::Vector2d(third, -tiny)).add("plain").endRow();
    w.add(1e-3).add(Eigen::Vector2d(2.0, NAN)).add("a, \"quoted\" note").endRow();
    EXPECT_EQ(w.rows(), 2);
  }
  std::istringstream in(readAll(path));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,x0,x1,note");
  std::getline(in, line);
  std::istringstream cells(line);
  std::string c;
  std::getline(cells, c, ',');
  EXPECT_EQ(std::stod(c), 0.0);
  std::getline(cells, c, ',');
  EXPECT_EQ(std::stod(c), third);  // shortest round-trip form: exact
  std::getline(cells, c, ',');
  EXPECT_EQ(std::stod(c), -tiny);
  std::getline(cells, c, ',');
  EXPECT_EQ(c, "plain");
  std::getline(in, line);
  EXPECT_EQ(line, "0.001,2,nan,\"a, \"\"quoted\"\" note\"");
}

TEST(HybridCsv, RejectsBadRowsAndColumns) {
  const std::string path = std::string(RCBF_BINARY_DIR) + "/test_hybrid_csv_bad.csv";
  CsvWriter w(path, {"a", "b"});
  w.add(1.0);
  EXPECT_THROW(w.endRow(), std::invalid_argument);
  w.add(2.0);
  EXPECT_THROW(w.add(3.0), std::invalid_argument);
  EXPECT_THROW(CsvWriter(path, {"a", "a"}), std::invalid_argument);
  EXPECT_THROW(CsvWriter(path, {}), std::invalid_argument);
  EXPECT_THROW(CsvWriter("/nonexistent-dir/x.csv", {"a"}), std::invalid_argument);
}

}  // namespace
}  // namespace rcbf::hybrid
