// Component::run: the lifecycle walk with clean signal handling.
#include "passid/dds/component.hpp"

#include <chrono>
#include <exception>
#include <iostream>

#include "passid/dds/shutdown_signal.hpp"

namespace passid::dds {

const char* to_string(LifecycleState state) {
  switch (state) {
    case LifecycleState::Unconfigured:
      return "unconfigured";
    case LifecycleState::Inactive:
      return "inactive";
    case LifecycleState::Active:
      return "active";
    case LifecycleState::Finalized:
      return "finalized";
  }
  return "?";
}

bool Component::start() {
  try {
    // how long each transition took: a slow start (discovery, a late plan) shows in the log
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    configure();
    state_ = LifecycleState::Inactive;
    const auto t1 = Clock::now();
    activate();
    state_ = LifecycleState::Active;
    const auto ms = [](Clock::duration d) {
      return std::chrono::duration_cast<std::chrono::milliseconds>(d).count();
    };
    std::cout << "passid-" << name_ << ": configured in " << ms(t1 - t0) << " ms, active in "
              << ms(Clock::now() - t1) << " ms" << std::endl;
    return true;
  } catch (const std::exception& e) {
    std::cerr << "passid-" << name_ << ": " << e.what() << "\n";
    try {
      shutdown();
    } catch (...) {
    }
    state_ = LifecycleState::Finalized;
    return false;
  }
}

bool Component::step() {
  try {
    return spinOnce();
  } catch (const std::exception& e) {
    std::cerr << "passid-" << name_ << ": " << e.what() << "\n";
    failed_ = true;
    return false;
  }
}

bool Component::stop() {
  bool ok = !failed_;
  try {
    deactivate();
    state_ = LifecycleState::Inactive;
    shutdown();
  } catch (const std::exception& e) {
    std::cerr << "passid-" << name_ << ": while stopping: " << e.what() << "\n";
    ok = false;
  }
  state_ = LifecycleState::Finalized;
  return ok;
}

int Component::run() {
  ShutdownSignal::install();
  if (!start()) return 1;
  while (!ShutdownSignal::waitFor(std::chrono::milliseconds(100)))
    if (!step()) break;
  return stop() ? 0 : 1;
}

}  // namespace passid::dds
