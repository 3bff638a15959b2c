// Collects (row, column, value) triplets and turns them into a CscPattern
// plus values: rows sorted within a column, duplicates summed.
#pragma once
#include <tuple>
#include <vector>
#include "qp/qp_problem.hpp"

namespace trajgen {

class CscBuilder {
 public:
  explicit CscBuilder(int cols) : cols_(cols) {}
  void add(int row, int col, double value) { entries_.emplace_back(col, row, value); }
  void finish(int rows, CscPattern& pattern, std::vector<double>& values) const;

 private:
  int cols_;
  std::vector<std::tuple<int, int, double>> entries_;  // col, row, value
};

}  // namespace trajgen
