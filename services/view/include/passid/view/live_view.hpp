// `passid view` on a live system: DDS readers of the robot, the tank, the controller, the monitor,
// the events and the parameters, decimated into the page's stream; the page's gain requests sent
// through the parameter service.
#pragma once

#include <memory>
#include <string>

#include "passid/dds/participant.hpp"
#include "passid/view/web_server.hpp"

namespace passid::view {

struct ViewRates {
  double plot_hz = 50.0;  ///< series rows per second (each one TankState)
  double pose_hz = 30.0;  ///< poses per second
};

struct LiveViewOptions {
  dds::ParticipantOptions dds;  ///< domain, namespace, security (identity: operator by default)
  ViewRates rates;
  std::string hand_task = "hand_motion";  ///< the task whose reference is drawn as the target
  std::string scenario_file{};     ///< its sim.bodies are drawn (the world's boxes are on no topic)
  double request_timeout_s = 5.0;  ///< a set_param without verdict by then: "no_answer"
  std::size_t history_rows = 30000;  ///< series rows a late page gets (10 min at 50 Hz)
};

class LiveView {
 public:
  /// Raises DdsError / std::runtime_error naming what failed (a profile, the port, the page).
  LiveView(LiveViewOptions options, WebServerOptions server);
  ~LiveView();
  LiveView(const LiveView&) = delete;
  LiveView& operator=(const LiveView&) = delete;
  unsigned short port() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace passid::view
