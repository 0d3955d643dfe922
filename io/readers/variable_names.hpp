#pragma once
// A layout's own variable name for each CF quantity, overridable from the scenario
// (forecast.variables: {quantity: name}).
#include <map>
#include <string>

namespace tideplan {

class VariableNames {
 public:
  // InputError when an override names a quantity the layout does not know.
  VariableNames(const std::string& layout, std::map<std::string, std::string> defaults,
                const std::map<std::string, std::string>& overrides);
  const std::string& operator[](const std::string& quantity) const;
  bool overridden(const std::string& quantity) const { return overridden_.count(quantity) > 0; }

 private:
  std::map<std::string, std::string> names_;
  std::map<std::string, bool> overridden_;
};

}  // namespace tideplan
