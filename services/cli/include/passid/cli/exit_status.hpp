// A subcommand's exit status carried out of a CLI11 callback to main().
#pragma once

namespace passid::cli {

/// Thrown by a subcommand that ends with a status other than 0 (the message is already printed).
struct ExitStatus {
  int code;
};

}  // namespace passid::cli
