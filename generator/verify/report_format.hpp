// How a VerifyReport is shown: a readable text report, or one JSON object.
#pragma once
#include <string>
#include <nlohmann/json.hpp>
#include "verify/verifier.hpp"

namespace trajgen {

std::string format_report_text(const VerifyReport& report);
nlohmann::json report_to_json(const VerifyReport& report);

}  // namespace trajgen
