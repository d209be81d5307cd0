// Controller::step: dynamics -> stacked tasks -> tank stage (eq. 12-33) -> QP (eq. 41) -> tau.
#include "passid/wbc/controller.hpp"

#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "passid/dynamics/configuration.hpp"
#include "passid/dynamics/cycle.hpp"
#include "passid/dynamics/kinematics.hpp"

namespace passid::wbc {

using namespace passid::dynamics;
using Clock = std::chrono::steady_clock;

namespace {

// In-place lower Cholesky factor of the lower triangle of A, left-looking (one matrix-vector
// product per column; at n = 38 faster than Eigen's blocked LLT). work: size >= n.
void choleskyLower(Eigen::MatrixXd& A, Eigen::VectorXd& work) {
  const Eigen::Index n = A.rows();
  for (Eigen::Index c = 0; c < n; ++c) {
    auto col = A.col(c).tail(n - c);
    if (c > 0) {
      work.head(c) = A.row(c).head(c).transpose();
      col.noalias() -= A.block(c, 0, n - c, c) * work.head(c);
    }
    const double l = std::sqrt(col[0]);
    col[0] = l;
    if (c + 1 < n) col.tail(n - c - 1) /= l;
  }
}

// X <- (L L^T)^-1 X for a lower factor L.
template <typename Derived>
void choleskySolveInPlace(const Eigen::MatrixXd& L, const Eigen::MatrixBase<Derived>& X) {
  L.triangularView<Eigen::Lower>().solveInPlace(X);
  L.triangularView<Eigen::Lower>().transpose().solveInPlace(X);
}

}  // namespace

const char* to_string(StepStatus status) {
  switch (status) {
    case StepStatus::Ok:
      return "ok";
    case StepStatus::Fallback:
      return "fallback";
    case StepStatus::BadState:
      return "bad_state";
  }
  return "?";
}

const char* to_string(ControllerMode mode) {
  return mode == ControllerMode::Passive ? "passive" : "classic";
}

/// Preallocated buffers of the stacked motion tasks and the tank stage.
struct Controller::Stack {
  int Lmax = 0;
  Eigen::MatrixXd J, Jw;                             // stacked J, W J (Lmax x nv)
  Eigen::VectorXd drift, e, e_dot, xd, xdd, kp, kd;  // stacked rows
  Eigen::VectorXd w, w_cost, o, wo;                  // tank weights, QP weights, task law o
  std::vector<int> sel;                  // per row: selected velocity coordinate, or -1 (dense row)
  int L_dense = 0;                       // rows [0, L_dense) are dense, [L_dense, L) selection rows
  int L_contacts = 0;                    // rows [0, L_contacts) are the contacts' motion tasks
  std::vector<int> layout, layout_prev;  // which tasks fill the stack, in order
  int L_prev = 0;
  Eigen::MatrixXd K;           // J^T W J (nv x nv), lower triangle
  Eigen::MatrixXd llt, llt_prev;  // its lower Cholesky factor, this and the previous cycle
  Eigen::MatrixXd J_prev, Jw_prev, M_prev;
  Eigen::MatrixXd X, JtWX, U;  // right-hand sides, J^T W X, J^+ X (5 columns)
  Eigen::MatrixXd G;           // sum_k J_k^T T_k, nv x nf
  Matrix6X J6;
  Eigen::VectorXd Mv, tmp, f_prev, tau_last, tau_ws;
  Eigen::VectorXd p_force, p_contact;  // contact power per unit force: force-task / other contacts
  double b_sigma_free = 0.0, v_h = 0.0, rate_floor = 0.0;
  // Storage bookkeeping (README.md, "Storage of the scaled tasks"): beta gamma S of the last
  // cycle, and what the tank pays this cycle so that H moves exactly as its rate says.
  double prev_scaled_s = 0.0, prev_bg = 1.0, storage_correction = 0.0;
  bool have_prev_storage = false;
  Eigen::Matrix<double, 6, Eigen::Dynamic> Tw;  // weighted force generator of a force task
  std::vector<Vector6> twist;                   // per contact, local twist
};

Controller::Controller(const Model& model, const ControllerSettings& settings)
    : model_(model), settings_(settings), data_(model), tank_(settings.tank) {
  if (const std::string why = settings.tank.validate(); !why.empty())
    throw std::invalid_argument(why);
  if (!(settings.dt > 0.0) || !std::isfinite(settings.dt))
    throw std::invalid_argument("controller dt = " + std::to_string(settings.dt) + " must be > 0");
}

Controller::~Controller() = default;

template <typename T>
T& Controller::adopt(std::unique_ptr<T> task) {
  T& ref = *task;
  tasks_.push_back(std::move(task));
  task_active_.push_back(true);
  allocated_ = false;
  return ref;
}

SE3Task& Controller::addSE3Task(const std::string& name, const std::string& frame) {
  return adopt(std::make_unique<SE3Task>(name, model_, model_.requireFrame(frame)));
}

ComTask& Controller::addComTask(const std::string& name) {
  return adopt(std::make_unique<ComTask>(name));
}

PostureTask& Controller::addPostureTask(const std::string& name) {
  return adopt(std::make_unique<PostureTask>(name, model_));
}

AngularMomentumTask& Controller::addAngularMomentumTask(const std::string& name) {
  return adopt(std::make_unique<AngularMomentumTask>(name));
}

Contact& Controller::addContact(const ContactConfig& config) {
  contacts_.push_back(std::make_unique<Contact>(config, model_));
  allocated_ = false;
  return *contacts_.back();
}

ForceTask& Controller::addForceTask(const std::string& name, const std::string& contact_name) {
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    if (contacts_[k]->name() == contact_name) {
      force_tasks_.push_back(std::make_unique<ForceTask>(name, static_cast<int>(k)));
      force_active_.push_back(false);
      return *force_tasks_.back();
    }
  }
  throw std::invalid_argument("force task '" + name + "': no contact named '" + contact_name + "'");
}

MotionTask* Controller::task(const std::string& name) {
  for (auto& t : tasks_)
    if (t->name() == name) return t.get();
  return nullptr;
}

Contact* Controller::contact(const std::string& name) {
  for (auto& c : contacts_)
    if (c->name() == name) return c.get();
  return nullptr;
}

ForceTask* Controller::forceTask(const std::string& name) {
  for (auto& f : force_tasks_)
    if (f->name() == name) return f.get();
  return nullptr;
}

void Controller::setTaskActive(const std::string& name, bool active) {
  for (std::size_t i = 0; i < tasks_.size(); ++i)
    if (tasks_[i]->name() == name) {
      task_active_[i] = active;
      return;
    }
  throw std::invalid_argument("no task named '" + name + "'");
}

bool Controller::taskActive(const std::string& name) const {
  for (std::size_t i = 0; i < tasks_.size(); ++i)
    if (tasks_[i]->name() == name) return task_active_[i];
  return false;
}

void Controller::setForceTaskActive(const std::string& name, bool active) {
  for (std::size_t i = 0; i < force_tasks_.size(); ++i)
    if (force_tasks_[i]->name() == name) {
      if (active && !force_active_[i]) force_tasks_[i]->resetIntegral();
      force_active_[i] = active;
      return;
    }
  throw std::invalid_argument("no force task named '" + name + "'");
}

void Controller::activateContact(const std::string& name, const Eigen::VectorXd& q) {
  Contact* c = contact(name);
  if (!c) throw std::invalid_argument("no contact named '" + name + "'");
  forwardKinematics(model_, data_, q);
  c->activate(framePlacement(model_, data_, c->frame()));
}

void Controller::releaseContact(const std::string& name, double t, double duration) {
  Contact* c = contact(name);
  if (!c) throw std::invalid_argument("no contact named '" + name + "'");
  c->release(t, duration);
}

void Controller::allocate() {
  const int nv = model_.nv;
  nf_ = 0;
  force_offset_.clear();
  for (auto& c : contacts_) {
    force_offset_.push_back(nf_);
    nf_ += c->numForces();
  }
  stack_ = std::make_unique<Stack>();
  Stack& s = *stack_;
  s.Lmax = 0;
  for (auto& t : tasks_) s.Lmax += t->fullDim();
  s.Lmax += 6 * static_cast<int>(contacts_.size());
  auto vec = [&](Eigen::VectorXd& x) { x = Eigen::VectorXd::Zero(s.Lmax); };
  s.J = s.Jw = s.J_prev = s.Jw_prev = Eigen::MatrixXd::Zero(s.Lmax, nv);
  for (Eigen::VectorXd* x :
       {&s.drift, &s.e, &s.e_dot, &s.xd, &s.xdd, &s.kp, &s.kd, &s.w, &s.w_cost, &s.o, &s.wo})
    vec(*x);
  s.sel.assign(s.Lmax, -1);
  s.layout.reserve(tasks_.size() + contacts_.size());
  s.layout_prev.reserve(tasks_.size() + contacts_.size());
  s.K = s.M_prev = Eigen::MatrixXd::Zero(nv, nv);
  s.llt = s.llt_prev = Eigen::MatrixXd::Zero(nv, nv);
  s.X = Eigen::MatrixXd::Zero(s.Lmax, 5);
  s.JtWX = s.U = Eigen::MatrixXd::Zero(nv, 5);
  s.G = Eigen::MatrixXd::Zero(nv, nf_);
  s.J6 = Matrix6X::Zero(6, nv);
  s.Mv = s.tmp = Eigen::VectorXd::Zero(nv);
  int max_forces = 0;
  for (auto& c : contacts_) max_forces = std::max(max_forces, c->numForces());
  s.Tw = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, max_forces);
  s.f_prev = s.p_force = s.p_contact = Eigen::VectorXd::Zero(nf_);
  s.tau_last = s.tau_ws = Eigen::VectorXd::Zero(model_.nj);
  s.twist.assign(contacts_.size(), Vector6::Zero());

  const int n = nv + nf_;
  int m = model_.nj + 2;  // torque rows, contact rows, two passivity rows
  for (auto& c : contacts_) m += c->numRows();
  problem_.H = Eigen::MatrixXd::Zero(n, n);
  problem_.g = Eigen::VectorXd::Zero(n);
  problem_.A = Eigen::MatrixXd::Zero(6, n);
  problem_.b = Eigen::VectorXd::Zero(6);
  problem_.C = Eigen::MatrixXd::Zero(m, n);
  problem_.l = Eigen::VectorXd::Zero(m);
  problem_.u = Eigen::VectorXd::Zero(m);
  problem_.x_lo = Eigen::VectorXd::Constant(n, -qp::kInf);
  problem_.x_hi = Eigen::VectorXd::Constant(n, qp::kInf);
  for (int k = 0; k < nf_ / 3; ++k) problem_.x_lo[nv + 3 * k + 2] = 0.0;  // f_z >= 0
  solver_.resize(n, 6, m, true);
  out_.tau = Eigen::VectorXd::Zero(model_.nj);
  out_.a = Eigen::VectorXd::Zero(nv);
  out_.forces = Eigen::VectorXd::Zero(nf_);
  warm_ = false;
  allocated_ = true;
}

int Controller::stackTasks(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  Stack& s = *stack_;
  s.layout.clear();
  int L = 0;
  auto add = [&](MotionTask& task, int id, bool in_cost) {
    const int d = task.dim();
    task.compute(model_, data_, q, v,
                 MotionRows{s.J.middleRows(L, d), s.drift.segment(L, d), s.e.segment(L, d),
                            s.e_dot.segment(L, d), s.xd.segment(L, d), s.xdd.segment(L, d)});
    s.kp.segment(L, d) = task.kp();
    s.kd.segment(L, d) = task.kd();
    s.w.segment(L, d).setConstant(task.weight());
    s.w_cost.segment(L, d).setConstant(in_cost ? task.weight() : 0.0);
    for (int k = 0; k < d; ++k) s.sel[L + k] = task.selectedCoordinate(k);
    s.layout.push_back(id);
    L += d;
  };
  const bool contacts_in_cost = settings_.contact_mode == ContactMode::Cost;
  for (std::size_t k = 0; k < contacts_.size(); ++k)
    if (contacts_[k]->inQp())
      add(contacts_[k]->motionTask(), static_cast<int>(tasks_.size() + k), contacts_in_cost);
  s.L_contacts = L;
  // Dense tasks first, then the selection tasks (posture), whose rows skip the dense products.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < tasks_.size(); ++i) {
      const bool selection = tasks_[i]->dim() > 0 && tasks_[i]->selectedCoordinate(0) >= 0;
      if (task_active_[i] && selection == (pass == 1)) add(*tasks_[i], static_cast<int>(i), true);
    }
    if (pass == 0) s.L_dense = L;
  }
  // Task law o = xddot* - Jdot v - Kp e - Kd edot (eq. 4, 15).
  s.o.head(L) = s.xdd.head(L) - s.drift.head(L) - s.kp.head(L).cwiseProduct(s.e.head(L)) -
                s.kd.head(L).cwiseProduct(s.e_dot.head(L));
  return L;
}

void Controller::weightedNormal(int L, Eigen::Ref<Eigen::MatrixXd> K) {
  Stack& s = *stack_;
  const int Ld = s.L_dense;
  s.Jw.topRows(Ld) = s.w.head(Ld).asDiagonal() * s.J.topRows(Ld);
  K.triangularView<Eigen::Lower>() = s.J.topRows(Ld).transpose() * s.Jw.topRows(Ld);
  for (int r = Ld; r < L; ++r) K(s.sel[r], s.sel[r]) += s.w[r];
}

void Controller::weightedTransposeProduct(int L, const Eigen::MatrixXd& Jw,
                                          const Eigen::Ref<const Eigen::MatrixXd>& X,
                                          Eigen::Ref<Eigen::MatrixXd> out) const {
  const Stack& s = *stack_;
  const int Ld = s.L_dense;
  out.noalias() = Jw.topRows(Ld).transpose() * X.topRows(Ld);
  for (int r = Ld; r < L; ++r) out.row(s.sel[r]) += s.w[r] * X.row(r);
}

void Controller::contactJacobians() {
  Stack& s = *stack_;
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    const Contact& c = *contacts_[k];
    frameJacobian(model_, data_, c.frame(), ReferenceFrame::Local, s.J6);
    s.G.middleCols(force_offset_[k], c.numForces()).noalias() = s.J6.transpose() * c.generator();
    s.twist[k] = frameVelocity(model_, data_, c.frame(), ReferenceFrame::Local).toVector();
  }
}

void Controller::tankStage(int L, const Eigen::VectorXd& v) {
  Stack& s = *stack_;
  TankTelemetry& tm = out_.tank;
  const Eigen::MatrixXd& M = data_.M;
  // Weighted pseudo-inverse J^+ = (J^T W J)^-1 J^T W (eq. 16 with the QP's weights).
  weightedNormal(L, s.K);
  s.llt.triangularView<Eigen::Lower>() = s.K;
  choleskyLower(s.llt, s.tmp);
  // Columns: e, Kp e, Kd edot, xdot*, xddot* - Jdot v.
  s.X.col(0).head(L) = s.e.head(L);
  s.X.col(1).head(L) = s.kp.head(L).cwiseProduct(s.e.head(L));
  s.X.col(2).head(L) = s.kd.head(L).cwiseProduct(s.e_dot.head(L));
  s.X.col(3).head(L) = s.xd.head(L);
  s.X.col(4).head(L) = s.xdd.head(L) - s.drift.head(L);
  weightedTransposeProduct(L, s.Jw, s.X, s.U);
  choleskySolveInPlace(s.llt, s.U);
  s.Mv.noalias() = M * v;
  // Bilinear forms x^T Lambda y = (J^+ x)^T M (J^+ y) (eq. 17), with J^+ xdot = v (eq. 16).
  const auto ue = s.U.col(0), ukpe = s.U.col(1), ukde = s.U.col(2), uxd = s.U.col(3),
             uacc = s.U.col(4);
  s.tmp.noalias() = M * ukpe;
  const double s_now = 0.5 * ue.dot(s.tmp);
  const double damping = s.Mv.dot(ukde);                // xdot^T Lambda Kd edot
  const double ref_power = uxd.dot(s.tmp);              // xdot*^T Lambda Kp e
  const double inertial = s.Mv.dot(uacc);               // xdot^T Lambda (xddot* - Jdot v)
  const double edot_kp_e = s.Mv.dot(ukpe) - ref_power;  // edot^T Lambda Kp e
  // 1/2 e^T Lambda_dot Kp e by finite differences of Lambda over one cycle (same tasks).
  double lambda_dot = 0.0;
  if (L == s.L_prev && s.layout == s.layout_prev) {
    weightedTransposeProduct(L, s.Jw_prev, s.X.leftCols<2>(), s.JtWX.leftCols<2>());
    choleskySolveInPlace(s.llt_prev, s.JtWX.leftCols<2>());
    s.tmp.noalias() = s.M_prev * s.JtWX.col(1);
    const double s_prev = 0.5 * s.JtWX.col(0).dot(s.tmp);
    lambda_dot = (s_now - s_prev) / settings_.dt;
  }
  // Contact powers are linear in the forces: (J_k v)^T T_k f_k = p^T f. The force task's
  // contact counts in B_sigma (eq. 25), the others in B_phi (eq. 26).
  s.p_force.setZero();
  s.p_contact.setZero();
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    const Contact& c = *contacts_[k];
    bool has_force_task = false;
    for (std::size_t i = 0; i < force_tasks_.size(); ++i)
      if (force_active_[i] && force_tasks_[i]->contact() == static_cast<int>(k))
        has_force_task = true;
    (has_force_task ? s.p_force : s.p_contact).segment(force_offset_[k], c.numForces()).noalias() =
        c.generator().transpose() * s.twist[k];
  }
  s.b_sigma_free = damping + ref_power - lambda_dot - inertial;  // eq. 25 without the force term
  s.v_h = v.dot(data_.nle);
  // The valves are set with the previous cycle's forces (the QP has not chosen this cycle's).
  tm.b_sigma = s.b_sigma_free + s.p_force.dot(s.f_prev);
  tm.b_phi = s.v_h - s.p_contact.dot(s.f_prev);
  tm.s = s_now;
  tm.lambda_dot_term = lambda_dot;
  tm.s_dot = edot_kp_e + lambda_dot;  // eq. 18
  TankCoefficients c = tank_.coefficients(tm.b_sigma, tm.b_phi);
  tm.alpha = c.alpha;
  tm.beta = c.beta;
  tm.gamma = c.gamma;
  // The QP applies the tasks scaled by beta gamma (eq. 31): the springs it applies store
  // beta gamma S. The tank pays (or receives) the change of that storage the rate beta gamma
  // Sdot does not account for: a change of beta gamma, of the task set or of a gain, and the
  // discretisation remainder, so that H = beta gamma S + E_tank moves by exactly Hdot dt.
  // Re-engaging the scaled springs costs (bg - bg_prev) S: beta gamma rises no faster than
  // the tank above E_min can pay for it (the storage valve, README.md).
  if (s.have_prev_storage && c.beta * c.gamma > s.prev_bg && s_now > 0.0) {
    const double available = std::max(0.0, tank_.energy() - tank_.parameters().e_min);
    const double bg_max = s.prev_bg + available / s_now;
    if (c.beta * c.gamma > bg_max && c.beta > 0.0) c.gamma = bg_max / c.beta;
    tm.gamma = c.gamma;
  }
  const double bg_now = c.beta * c.gamma;
  s.storage_correction = s.have_prev_storage
                             ? bg_now * tm.s_dot * settings_.dt - (bg_now * s_now - s.prev_scaled_s)
                             : 0.0;
  tm.storage_correction = s.storage_correction;
  s.rate_floor = tank_.admissibleRate(-qp::kInf, settings_.dt, s.storage_correction);
  tm.energy_rate = tank_.admissibleRate(EnergyTank::rate(c, tm.b_sigma, tm.b_phi), settings_.dt,
                                        s.storage_correction);
  tm.h_dot = c.beta * c.gamma * tm.s_dot + tm.energy_rate;  // eq. 33 (re-evaluated after the QP)

  // Keep this cycle's matrices for the next Lambda_dot.
  s.Jw_prev.topRows(s.L_dense) = s.Jw.topRows(s.L_dense);
  s.llt_prev.swap(s.llt);  // O(1); s.llt is refactored next cycle
  s.M_prev = M;
  s.L_prev = L;
  s.layout_prev = s.layout;
}

void Controller::buildQp(int L, const Eigen::VectorXd& v) {
  Stack& s = *stack_;
  const int nv = model_.nv, nj = model_.nj;
  const bool passive = settings_.mode == ControllerMode::Passive;
  const double scale = passive ? out_.tank.beta * out_.tank.gamma : 1.0;  // eq. 31, 41
  qp::Problem& P = problem_;
  const Eigen::MatrixXd& M = data_.M;
  const Eigen::VectorXd& h = data_.nle;

  // Cost: sum_i lambda_i ||O_i y - beta gamma o_i||^2 (eq. 41) + regularisation.
  P.H.setZero();
  P.g.setZero();
  // H_aa = J^T W_cost J: the tank's J^T W J, less the contact rows when they are constraints.
  P.H.topLeftCorner(nv, nv) = s.K;
  if (settings_.contact_mode == ContactMode::Constraint && s.L_contacts > 0)
    P.H.topLeftCorner(nv, nv).noalias() -=
        s.J.topRows(s.L_contacts).transpose() * s.Jw.topRows(s.L_contacts);
  s.wo.head(L) = s.w_cost.head(L).cwiseProduct(s.o.head(L));
  P.g.head(nv).noalias() = s.J.topRows(s.L_dense).transpose() * s.wo.head(s.L_dense);
  for (int r = s.L_dense; r < L; ++r) P.g[s.sel[r]] += s.wo[r];
  P.g.head(nv) *= -scale;
  P.H.diagonal().head(nv).array() += settings_.acceleration_regularisation;
  // K holds its lower triangle only; mirror it so that the recorded problem is symmetric.
  P.H.topLeftCorner(nv, nv).triangularView<Eigen::StrictlyUpper>() =
      P.H.topLeftCorner(nv, nv).transpose();
  P.H.diagonal().tail(nf_).array() += settings_.force_regularisation;
  for (std::size_t i = 0; i < force_tasks_.size(); ++i) {
    if (!force_active_[i]) continue;
    ForceTask& ft = *force_tasks_[i];
    const Contact& c = *contacts_[ft.contact()];
    if (!c.inQp()) continue;
    const Vector6 o_f = ft.update(settings_.dt);  // eq. 6
    const int off = nv + force_offset_[ft.contact()], nc = c.numForces();
    const Eigen::MatrixXd& T = c.generator();
    const Vector6 wm = ft.weight() * ft.mask();
    s.Tw.leftCols(nc) = wm.asDiagonal() * T;
    P.H.block(off, off, nc, nc).noalias() += T.transpose() * s.Tw.leftCols(nc);
    P.g.segment(off, nc).noalias() -= scale * (T.transpose() * wm.cwiseProduct(o_f));
  }

  // Floating-base rows of eq. 2: M_u a - (J_c^T T)_u f = -h_u.
  P.A.leftCols(nv) = M.topRows<6>();
  P.A.rightCols(nf_) = -s.G.topRows<6>();
  P.b = -h.head<6>();

  // Torque bounds: tau = M_j a + h_j - G_j f in [-tau_max, tau_max].
  P.C.topLeftCorner(nj, nv) = M.bottomRows(nj);
  P.C.block(0, nv, nj, nf_) = -s.G.bottomRows(nj);
  P.l.head(nj) = -model_.effort_limit - h.tail(nj);
  P.u.head(nj) = model_.effort_limit - h.tail(nj);
  int row = nj;
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    const Contact& c = *contacts_[k];
    const int r = c.numRows();
    P.C.middleRows(row, r).leftCols(nv).setZero();
    c.writeRows(P.C.block(row, nv + force_offset_[k], r, c.numForces()), P.l.segment(row, r),
                P.u.segment(row, r));
    row += r;
  }
  // Passivity (eq. 41): Hdot(f) <= -qdot^T tau(y), with the tank's flows evaluated at the QP's
  // own forces, so that eq. 34 holds for the torque actually sent:
  //   Hdot = bg Sdot + clamp(dE(f), floor, ceiling), dE(f) = (1 - alpha)(bg B_sigma(f) - B_phi(f)),
  // enforced as two rows, bg Sdot + dE(f) <= P and bg Sdot + floor <= P (clamp <= max).
  const auto qdot = v.tail(nj);
  const TankTelemetry& tm = out_.tank;
  const double bg = tm.beta * tm.gamma, open = 1.0 - tm.alpha;
  P.C.row(row).head(nv).noalias() = qdot.transpose() * M.bottomRows(nj);
  P.C.row(row).tail(nf_).setZero();  // -(qdot^T G_j): "= -(product)" would be a temporary
  P.C.row(row).tail(nf_).noalias() -= qdot.transpose() * s.G.bottomRows(nj);
  P.C.row(row + 1) = P.C.row(row);
  P.C.row(row).tail(nf_) += open * (bg * s.p_force + s.p_contact).transpose();
  P.l[row] = P.l[row + 1] = -qp::kInf;
  P.u[row] = passive ? -qdot.dot(h.tail(nj)) - bg * tm.s_dot - open * (bg * s.b_sigma_free - s.v_h)
                     : qp::kInf;
  P.u[row + 1] = passive ? -qdot.dot(h.tail(nj)) - bg * tm.s_dot - s.rate_floor : qp::kInf;
}

void Controller::fallback(const Eigen::VectorXd& v) {
  Stack& s = *stack_;
  const int nj = model_.nj;
  if (have_last_tau_) {
    out_.tau = s.tau_last;
  } else {
    out_.tau = data_.nle.tail(nj);  // gravity and velocity terms as if the base were fixed
  }
  if (v.size() == model_.nv && v.allFinite()) out_.tau -= settings_.fallback_damping * v.tail(nj);
  out_.tau = out_.tau.cwiseMax(-model_.effort_limit).cwiseMin(model_.effort_limit);
  if (!out_.tau.allFinite()) out_.tau.setZero();
}

const ControllerOutput& Controller::step(double t, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& v) {
  if (!allocated_) allocate();
  Stack& s = *stack_;
  const auto t0 = Clock::now();
  out_.t = t;
  if (!dynamics::checkState(model_, q, v).empty()) {  // wrong size, NaN, bad quaternion
    out_.status = StepStatus::BadState;
    if (have_last_tau_) out_.tau = s.tau_last;
    return out_;
  }
  for (auto& c : contacts_) c->update(t);

  computeCycleTerms(model_, data_, q, v);
  contactJacobians();
  const int L = stackTasks(q, v);
  const auto t1 = Clock::now();

  tankStage(L, v);
  const auto t2 = Clock::now();

  buildQp(L, v);
  const auto t3 = Clock::now();

  qp::Settings qs = settings_.qp;
  qs.warm_start = warm_ && settings_.qp_warm_start;
  const qp::Status status = solver_.solve(problem_, qs);
  const auto t4 = Clock::now();
  out_.qp_status = status;
  out_.qp_iterations = solver_.result().iterations;

  const int nv = model_.nv, nj = model_.nj;
  bool ok = status == qp::Status::Optimal;
  if (ok) {
    const Eigen::VectorXd& y = solver_.result().x;
    out_.a = y.head(nv);
    out_.forces = y.tail(nf_);
    // tau from eq. 2.
    s.tau_ws.noalias() = data_.M.bottomRows(nj) * out_.a;
    s.tau_ws += data_.nle.tail(nj);
    s.tau_ws.noalias() -= s.G.bottomRows(nj) * out_.forces;
    ok = s.tau_ws.allFinite();
  }
  if (ok) {
    out_.tau = s.tau_ws.cwiseMax(-model_.effort_limit).cwiseMin(model_.effort_limit);
    s.tau_last = out_.tau;
    s.f_prev = out_.forces;
    have_last_tau_ = true;
    warm_ = true;
    out_.status = StepStatus::Ok;
  } else {
    fallback(v);
    warm_ = false;
    out_.status = StepStatus::Fallback;
  }

  // Tank bookkeeping with the forces and torque actually chosen (eq. 25-27, 33).
  TankTelemetry& tm = out_.tank;
  if (ok) {
    tm.b_sigma = s.b_sigma_free + s.p_force.dot(out_.forces);
    tm.b_phi = s.v_h - s.p_contact.dot(out_.forces);
    const TankCoefficients c{tm.alpha, tm.beta, tm.gamma};
    tm.energy_rate = tank_.admissibleRate(EnergyTank::rate(c, tm.b_sigma, tm.b_phi), settings_.dt,
                                          s.storage_correction);
    tm.h_dot = tm.beta * tm.gamma * tm.s_dot + tm.energy_rate;
  }
  tank_.integrate(tm.energy_rate, settings_.dt, s.storage_correction);
  tm.energy = tank_.energy();
  tm.port_power = -v.tail(nj).dot(out_.tau);
  s.prev_bg = tm.beta * tm.gamma;
  s.prev_scaled_s = s.prev_bg * tm.s;
  s.have_prev_storage = true;
  tm.h = s.prev_scaled_s + tm.energy;  // the storage of the scaled tasks plus the tank
  // eq. 35: H + kinetic (1/2 v^T M v, with this cycle's M v) + potential (-m g^T com) energy.
  tm.h_ext = tm.h + 0.5 * v.dot(s.Mv) - model_.total_mass * model_.gravity.dot(data_.com);

  const auto t5 = Clock::now();
  auto us = [](auto a, auto b) { return std::chrono::duration<double, std::micro>(b - a).count(); };
  out_.timings = {us(t0, t1), us(t1, t2), us(t2, t3), us(t3, t4), us(t0, t5)};
  return out_;
}

double Controller::checkLambdaKpPositivity() {
  if (!stack_ || stack_->L_prev == 0) return 0.0;
  Stack& s = *stack_;
  const int L = s.L_prev;
  // Lambda = J^+T M J^+ with J^+ = K^-1 (W J)^T.
  Eigen::MatrixXd Jp = (s.w.head(L).asDiagonal() * s.J.topRows(L)).transpose();
  choleskySolveInPlace(s.llt_prev, Jp);
  const Eigen::MatrixXd Lambda = Jp.transpose() * s.M_prev * Jp;
  const Eigen::MatrixXd LK = Lambda * s.kp.head(L).asDiagonal();
  const Eigen::MatrixXd sym = 0.5 * (LK + LK.transpose());
  const double min_eig =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(sym).eigenvalues().minCoeff();
  out_.tank.lambda_kp_min_eig = min_eig;
  return min_eig;
}

}  // namespace passid::wbc
