#pragma once
#include <stdexcept>
#include <string>

namespace tideplan {

// Bad usage, configuration or input data: the stage exits with status 2 and the message
// is the one line an operator reads, so it names the file, key or variable and what was
// expected. Anything else thrown is a failure of the program (exit status 1).
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace tideplan
