#include "qp/csc_builder.hpp"

#include <algorithm>

namespace trajgen {

void CscBuilder::finish(int rows, CscPattern& pattern, std::vector<double>& values) const {
  auto sorted = entries_;
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
    return std::tie(std::get<0>(a), std::get<1>(a)) < std::tie(std::get<0>(b), std::get<1>(b));
  });
  pattern.rows = rows;
  pattern.cols = cols_;
  pattern.colptr.assign(cols_ + 1, 0);
  pattern.rowind.clear();
  values.clear();
  int last_col = -1, last_row = -1;
  for (const auto& [c, r, v] : sorted) {
    if (c == last_col && r == last_row) {
      values.back() += v;
      continue;
    }
    pattern.rowind.push_back(r);
    values.push_back(v);
    pattern.colptr[c + 1]++;
    last_col = c;
    last_row = r;
  }
  for (int j = 0; j < cols_; ++j) pattern.colptr[j + 1] += pattern.colptr[j];
}

}  // namespace trajgen
