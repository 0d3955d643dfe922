#pragma once
// What load_scenario says of a scenario's YAML: the InputError's message, or "" when it is
// accepted. For the validation tests, which check the message names file, line and key.
#include <string>

#include "core/errors.hpp"
#include "io/scenario/scenario.hpp"
#include "tests/support/fixtures.hpp"

namespace tideplan::test {

inline std::string scenario_error(const std::string& yaml) {
  const auto dir = temp_dir("scenario-errors");
  write_text(dir / "s.yaml", yaml);
  try {
    load_scenario(dir / "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace tideplan::test
