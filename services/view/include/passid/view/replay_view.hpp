// `passid view RUN_DIR`: a recorded run played back into the same stream as a live system (one
// shared clock for every page: play, pause, seek, speed).
#pragma once

#include <memory>
#include <string>

#include "passid/view/live_view.hpp"
#include "passid/view/web_server.hpp"

namespace passid::view {

class ReplayView {
 public:
  /// Reads the run folder (the one with topics/, e.g. runs/<name>/passive); raises
  /// std::runtime_error naming the folder or file at fault.
  ReplayView(const std::string& run_dir, ViewRates rates, WebServerOptions server);
  ~ReplayView();
  ReplayView(const ReplayView&) = delete;
  ReplayView& operator=(const ReplayView&) = delete;
  unsigned short port() const;
  double duration() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace passid::view
