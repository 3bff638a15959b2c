// C literals for every emitter (qp/qp_emitter.cpp, model/layout_emitter.cpp):
// one way to write a double and one way to lay out an initialiser, so that
// every emitted file spells a number the same way. The emitted bytes are a
// contract (generated/ is compared byte for byte), so each table keeps the
// layout it was written with: the parameters below say which.
#pragma once
#include <string>
#include <vector>

namespace trajgen {

// Shortest round-trip literal of a double that reads back to the same bits,
// always with a '.' or an exponent so C never sees an int ("1e-09", "0.5",
// "-3.0"). Throws std::runtime_error for NaN or Inf (C has no literal).
std::string c_double(double value);

// A C initialiser "{...}" of the items (an empty list gives the one element
// "0": C has no zero-length arrays), each but the last followed by ','
// (the last too with trailing_comma).
//   per_row 0: "{ a, b, c,\n  d }", wrapped before 100 columns;
//   per_row k: "{\n  a, b, ... (k a row)\n  ...\n}".
std::string c_initializer(const std::vector<std::string>& items, int per_row = 0, bool trailing_comma = false);
std::string c_int_array(const std::vector<int>& values, int per_row = 0, bool trailing_comma = false);

}  // namespace trajgen
