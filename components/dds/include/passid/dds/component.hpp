// The component lifecycle (configure, activate, deactivate, shutdown) and its service main loop.
#pragma once

#include <string>

namespace passid::dds {

enum class LifecycleState { Unconfigured, Inactive, Active, Finalized };
const char* to_string(LifecycleState state);

/// A passid component. run() walks the lifecycle: configure() (read config, create DDS entities,
/// allocate), activate() (start acting on data), then waits for SIGINT/SIGTERM or
/// ShutdownSignal::request(), then deactivate() and shutdown(). Errors in configure/activate
/// end the run with a message and exit code 1.
class Component {
 public:
  explicit Component(std::string name) : name_(std::move(name)) {}
  virtual ~Component() = default;

  const std::string& name() const { return name_; }
  LifecycleState state() const { return state_; }

  int run();

  /// The same lifecycle in steps, for a process that hosts several components
  /// (passid-container): start() configures and activates (false after an error, reported and
  /// shut down); step() is one spinOnce() (false to stop, or after an error, reported);
  /// stop() deactivates and shuts down (false after an error, reported). run() is start(),
  /// step() every 100 ms until a signal or false, then stop().
  bool start();
  bool step();
  bool stop();

 protected:
  virtual void configure() = 0;
  virtual void activate() = 0;
  virtual void deactivate() = 0;
  virtual void shutdown() {}
  /// Called every 100 ms while active (progress, watchdogs); return false to stop.
  virtual bool spinOnce() { return true; }

 private:
  std::string name_;
  LifecycleState state_ = LifecycleState::Unconfigured;
  bool failed_ = false;  // step() caught an error: stop() reports failure
};

}  // namespace passid::dds
