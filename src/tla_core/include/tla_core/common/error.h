// The one exception type of the core: bad input (a parameter, a message field, an env name)
// rejected with a message that names the field and the value expected.
#pragma once

#include <stdexcept>
#include <string>

namespace tla {

class InvalidInput : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace tla
