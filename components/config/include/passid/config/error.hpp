// The one error of passid's configuration files and overrides: its message names file, field and
// value.
#pragma once

#include <stdexcept>
#include <string>

namespace passid::config {

/// A file, key or value that cannot be used: "<file>: <field>: <what>", the value quoted in <what>.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace passid::config
