#include "io/readers/variable_names.hpp"

#include <stdexcept>

#include "core/errors.hpp"

namespace tideplan {

VariableNames::VariableNames(const std::string& layout, std::map<std::string, std::string> defaults,
                             const std::map<std::string, std::string>& overrides)
    : names_(std::move(defaults)) {
  for (const auto& [quantity, name] : overrides) {
    if (!names_.count(quantity)) {
      std::string known;
      for (const auto& [q, n] : names_) known += (known.empty() ? "" : ", ") + q;
      throw InputError("forecast.variables." + quantity + ": not a quantity of layout " + layout +
                       " (expected one of: " + known + ")");
    }
    names_[quantity] = name;
    overridden_[quantity] = true;
  }
}

const std::string& VariableNames::operator[](const std::string& quantity) const {
  const auto it = names_.find(quantity);
  if (it == names_.end()) throw std::logic_error("no variable name for quantity " + quantity);
  return it->second;
}

}  // namespace tideplan
