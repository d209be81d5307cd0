// Contact: force generator T (eq. 7), linearised friction cones and the release ramp.
#include "passid/wbc/contact.hpp"

#include <cmath>
#include <stdexcept>

#include "passid/dynamics/spatial.hpp"

namespace passid::wbc {

namespace {
int frameOrThrow(const dynamics::Model& model, const ContactConfig& c) {
  const auto id = model.frameId(c.frame);
  if (!id)
    throw std::invalid_argument("contact '" + c.name + "': no frame named '" + c.frame + "'");
  if (c.vertices.cols() < 1 || !c.vertices.allFinite())
    throw std::invalid_argument("contact '" + c.name + "': needs at least one finite vertex");
  if (!(c.mu > 0.0) || !std::isfinite(c.mu))
    throw std::invalid_argument("contact '" + c.name + "': mu = " + std::to_string(c.mu) +
                                " must be positive and finite");
  if (!(c.min_normal_force >= 0.0) || !(c.max_normal_force >= c.min_normal_force) ||
      !std::isfinite(c.max_normal_force))
    throw std::invalid_argument("contact '" + c.name + "': normal force bounds [" +
                                std::to_string(c.min_normal_force) + ", " +
                                std::to_string(c.max_normal_force) + "] are not 0 <= min <= max");
  return *id;
}
}  // namespace

Contact::Contact(const ContactConfig& config, const dynamics::Model& model)
    : config_(config),
      frame_(frameOrThrow(model, config)),
      T_(Eigen::MatrixXd::Zero(6, 3 * config.vertices.cols())),
      task_(config.name, model, frame_) {
  for (int k = 0; k < numVertices(); ++k) {
    T_.block<3, 3>(0, 3 * k).setIdentity();
    T_.block<3, 3>(3, 3 * k) = dynamics::skew(config.vertices.col(k));
  }
  const double kd = config.kd >= 0.0 ? config.kd : 2.0 * std::sqrt(config.kp);
  task_.setGains(Eigen::VectorXd::Constant(6, config.kp), Eigen::VectorXd::Constant(6, kd));
  task_.setWeight(config.weight);
}

void Contact::activate(const dynamics::SE3& placement) {
  task_.setReference(placement);
  state_ = State::Active;
  max_now_ = config_.max_normal_force;
}

void Contact::release(double t, double duration) {
  if (state_ == State::Inactive) return;
  if (duration <= 0.0) {
    state_ = State::Inactive;
    max_now_ = 0.0;
    return;
  }
  // Ramp from the current bound, so a repeated release never raises it again.
  release_from_ = max_now_;
  state_ = State::Releasing;
  release_t_last_ = t;
  release_progress_ = 0.0;
  release_rate_ = 1.0;
  release_duration_ = duration;
}

bool Contact::update(double t) {
  if (state_ != State::Releasing) return false;
  release_progress_ += release_rate_ * std::max(0.0, t - release_t_last_) / release_duration_;
  release_t_last_ = std::max(release_t_last_, t);
  const double s = release_progress_;
  if (s >= 1.0) {
    state_ = State::Inactive;
    max_now_ = 0.0;
    return true;
  }
  max_now_ = release_from_ * (1.0 - std::max(0.0, s));
  return false;
}

void Contact::writeRows(Eigen::Ref<Eigen::MatrixXd> C, Eigen::Ref<Eigen::VectorXd> l,
                        Eigen::Ref<Eigen::VectorXd> u) const {
  C.setZero();
  const double inf = std::numeric_limits<double>::infinity();
  const double mu = config_.mu;
  for (int k = 0; k < numVertices(); ++k) {
    const int r = 4 * k, c = 3 * k;
    // |f_x| <= mu f_z and |f_y| <= mu f_z as four one-sided rows (eq. 7's linearised cones).
    C(r, c) = 1.0, C(r, c + 2) = -mu;
    C(r + 1, c) = -1.0, C(r + 1, c + 2) = -mu;
    C(r + 2, c + 1) = 1.0, C(r + 2, c + 2) = -mu;
    C(r + 3, c + 1) = -1.0, C(r + 3, c + 2) = -mu;
    l.segment<4>(r).setConstant(-inf);
    u.segment<4>(r).setZero();
    C(4 * numVertices(), c + 2) = 1.0;
  }
  l[4 * numVertices()] = minNormalForce();
  u[4 * numVertices()] = maxNormalForce();
}

}  // namespace passid::wbc
