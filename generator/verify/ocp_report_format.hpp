// How an OcpVerifyReport is shown: text like the geometric report, or one
// JSON object of the geometric report's top-level shape where it applies.
#pragma once
#include <string>
#include <nlohmann/json.hpp>
#include "verify/ocp_verifier.hpp"

namespace trajgen {

std::string format_ocp_report_text(const OcpVerifyReport& report);
nlohmann::json ocp_report_to_json(const OcpVerifyReport& report);

}  // namespace trajgen
