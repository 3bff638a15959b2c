// The QP instance exchange format of formats.md ("QP instance"):
//   {"n", "p", "m", "P" (upper CSC), "q", "A", "b", "G", "h", ["x", "objective"]}
// Unknown fields are ignored (dumps may carry extra ones); an optional
// "objective_constant" is read and written when non-zero.
#pragma once
#include <optional>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>
#include "qp/qp_problem.hpp"

namespace trajgen {

// Throws InputError "<field>: <reason>" (values must be finite, the
// patterns valid: sorted unique row indices, P upper triangle).
QpInstance qp_from_json(const nlohmann::json& j);
QpInstance read_qp_json_file(const std::string& path);  // message prefixed with the path

// x and objective are written when given.
nlohmann::json qp_to_json(const QpInstance& qp, const std::vector<double>* x = nullptr,
                          std::optional<double> objective = std::nullopt);

}  // namespace trajgen
