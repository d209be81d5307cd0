// SIGINT/SIGTERM turned into a process-wide stop request a component's main loop can wait on.
#pragma once

#include <chrono>

namespace passid::dds {

class ShutdownSignal {
 public:
  /// Installs the SIGINT and SIGTERM handlers (idempotent).
  static void install();
  static bool requested();
  /// Asks for a stop from inside the process (end of scenario, fatal error).
  static void request();
  /// Waits up to `timeout` for a stop request; true when one came.
  static bool waitFor(std::chrono::milliseconds timeout);
};

}  // namespace passid::dds
