// Shared by the tests/fuzz/fuzz_*.cpp harnesses.
//
// Policy: a reader may refuse its input only with trajgen::InputError (its
// documented contract: "throws InputError naming the field"). Any other
// exception escaping a reader, a crash, a sanitizer report, or a broken
// round trip is a finding: the harness prints what happened and aborts, so
// libFuzzer keeps the input as crash-<sha1>.
#pragma once
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>
#include <nlohmann/json.hpp>
#include "spec/spec.hpp"

namespace fuzz {

[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "\n==FUZZ FINDING== %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

// Runs body(); InputError is a refusal (returns false), anything else that
// escapes is a finding.
template <class Body>
bool accepted(const char* what, Body body) {
  try {
    body();
    return true;
  } catch (const trajgen::InputError&) {
    return false;
  } catch (const std::exception& e) {
    fail(std::string(what) + " threw " + typeid(e).name() + " (not InputError): " + e.what());
  } catch (...) {
    fail(std::string(what) + " threw a non-std exception");
  }
}

inline std::string text_of(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Two values that came from the same writer have the same text. (Compared as
// text: trajectory_to_json keeps NaN in the json value and dump() writes it
// as null, and NaN != NaN.)
inline void require_same(const nlohmann::json& a, const nlohmann::json& b, const char* what) {
  if (a.dump() != b.dump()) fail(std::string(what) + ": round trip changed the value\n first:  " + a.dump() +
                   "\n second: " + b.dump());
}

}  // namespace fuzz
