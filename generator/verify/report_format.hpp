// How a VerifyReport is shown: a readable text report, or one JSON object.
#pragma once
#include <string>
#include <nlohmann/json.hpp>
#include "verify/verifier.hpp"

namespace trajgen {

std::string format_report_text(const VerifyReport& report);
nlohmann::json report_to_json(const VerifyReport& report);

// The parts both kinds of report share (the OCP's: ocp_report_format.hpp).
// The table of checks, then every violation.
std::string format_checks_text(const std::vector<CheckSummary>& summary, const std::vector<Violation>& violations,
                               double tolerance);
// The Ad line ("mean over <prefix>1..<prefix><last>") and the flown path's judgement.
std::string format_flown_text(const Flyability& f, const FlownPath& flown, const char* point_prefix, int last_point);
nlohmann::json checks_to_json(const std::vector<CheckSummary>& summary);
nlohmann::json violations_to_json(const std::vector<Violation>& violations);
nlohmann::json flyability_to_json(const Flyability& f);
nlohmann::json flown_to_json(const Flyability& f, const FlownPath& flown);

}  // namespace trajgen
