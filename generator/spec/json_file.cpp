#include "spec/json_file.hpp"

#include <fstream>
#include <set>
#include <sstream>
#include <vector>
#include "spec/spec.hpp"

namespace trajgen {

nlohmann::json parse_json_text(const std::string& text, const std::string& origin) {
  // One set of seen keys per open object; nlohmann reports keys of the
  // innermost open object only, so a stack is enough.
  std::vector<std::set<std::string>> open_objects;
  std::string duplicate;
  const nlohmann::json::parser_callback_t watch_duplicates =
      [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        using Event = nlohmann::json::parse_event_t;
        if (event == Event::object_start) open_objects.emplace_back();
        if (event == Event::object_end && !open_objects.empty()) open_objects.pop_back();
        if (event == Event::key && !open_objects.empty() && duplicate.empty() &&
            !open_objects.back().insert(parsed.get<std::string>()).second)
          duplicate = parsed.get<std::string>();
        return true;
      };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text, watch_duplicates);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(origin + ": not valid JSON (" + e.what() + ")");
  }
  if (!duplicate.empty())
    throw InputError(origin + ": field \"" + duplicate + "\" appears twice in one object");
  return j;
}

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read file");
  return parse_json_text(text.str(), path);
}

}  // namespace trajgen
