// trajgen_scenarios: the scenarios of `trajgen bench SPEC --seed S --count N
// [--adversarial | --hard]` (random_scenario_valid, adversarial_scenario_valid
// or hard_scenario_valid of (seed, spec), seeds S..S+N-1: the same draws)
// written as scenario files (formats.md), so that scripts can run every
// approach of the paper's comparison on the same files
// (bench/ocp_compare/run.sh) and the OCP commands on the adversarial draws
// the geometric runtime is tested on (docs/verification.md).
#include <fstream>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/arguments.hpp"
#include "common/input_error.hpp"
#include "spec/hard_scenario.hpp"
#include "spec/output_file.hpp"
#include "spec/scenario.hpp"
#include "spec/spec.hpp"

using namespace trajgen;

namespace {

const char* kHelp =
    "usage: trajgen_scenarios SPEC [--seed S] [--count N] [--adversarial | --hard] -o DIR\n"
    "\n"
    "Writes DIR/seed_<s>.json for s = S..S+N-1 (default S = 1, N = 100): the scenario `trajgen\n"
    "bench SPEC` solves for seed s (random_scenario_valid: the paper's draw, placed in the spec's\n"
    "state bounds, the first valid one of the seed's stream); with --adversarial or --hard, the\n"
    "one `trajgen bench SPEC --adversarial` or `--hard` solves. DIR is replaced as a whole and\n"
    "may hold only seed_*.json files before. Exit status 0, or 2 on bad input.\n";

int run(const std::vector<std::string>& args) {
  const ParsedArgs a = parse_args(args, {"--seed", "--count", "-o"}, {"--help", "-h", "--adversarial", "--hard"});
  if (a.has("--help") || a.has("-h")) {
    std::cout << kHelp;
    return 0;
  }
  if (a.positional.size() != 1) throw UsageError("expected SPEC (try --help)");
  if (!a.has("-o")) throw UsageError("-o DIR is required");
  const auto seed0 = static_cast<unsigned long long>(whole_number(a, "--seed", 1, 0, 1LL << 62));
  const long long count = whole_number(a, "--count", 100, 1, 100000);
  const bool adversarial = a.has("--adversarial"), hard = a.has("--hard");
  if (adversarial && hard) throw UsageError("--adversarial and --hard are two different scenario sets; give one");
  const Spec spec = load_spec(a.positional[0]);
  static const std::regex ours("seed_[0-9]+\\.json");
  OutputSet outputs;
  const auto dir = outputs.stage_directory(a.value("-o"), [](const std::string& name) {
    return std::regex_match(name, ours);
  });
  for (long long i = 0; i < count; ++i) {
    const unsigned long long seed = seed0 + static_cast<unsigned long long>(i);
    std::ofstream f(dir / fmt::format("seed_{}.json", seed));
    const Scenario scenario = adversarial ? adversarial_scenario_valid(seed, spec)
                              : hard      ? hard_scenario_valid(seed, spec)
                                          : random_scenario_valid(seed, spec);
    f << scenario_to_json(scenario).dump(2) << "\n";
    if (!f) throw InputError(fmt::format("{}: cannot write seed_{}.json", a.value("-o"), seed));
  }
  outputs.commit();
  std::cout << fmt::format("wrote {} {}scenarios (seeds {}..{}) to {}\n", count,
                           adversarial ? "adversarial " : hard ? "hard " : "", seed0, seed0 + count - 1, a.value("-o"));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const std::exception& e) {
    std::cerr << "trajgen_scenarios: " << e.what() << "\n";
    return 2;
  }
}
