#pragma once
// The readers of scenario keys that several sections share: places, the keys of list items
// (which the defaults cannot describe) and plain names.
#include <string>
#include <vector>

#include "io/scenario/scenario.hpp"
#include "io/scenario/scenario_file.hpp"

namespace tideplan {

// A place at `key`: lon/lat or x_m/y_m; InputError naming the key when it is malformed, or
// missing and `required`.
Place read_place(const ScenarioFile& f, const std::string& key, bool required);

// Rejects a key under `key` that is not in `known` (a list item's keys).
void check_keys(const ScenarioFile& f, const std::string& key, const std::vector<std::string>& known);

// The name becomes part of the output folder (out/NAME) and file names, so it is a plain word.
extern const std::string kPlainName;
bool plain_name(const std::string& name);

}  // namespace tideplan
