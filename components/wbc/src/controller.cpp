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
  std::vector<int> contact_row;          // per contact: its first stack row, -1 when not in the QP
  std::vector<int> layout, layout_prev;  // which tasks fill the stack, in order
  int L_prev = 0;
  Eigen::MatrixXd K;              // J^T W J (nv x nv), lower triangle
  Eigen::MatrixXd llt, llt_prev;  // its lower Cholesky factor, this and the previous cycle
  Eigen::MatrixXd J_prev, Jw_prev, M_prev;
  Eigen::MatrixXd X, JtWX, U;  // right-hand sides, J^T W X, J^+ X (kColumns columns)
  Eigen::MatrixXd G;           // sum_k J_k^T T_k, nv x nf
  Matrix6X J6;
  Eigen::VectorXd Mv, tmp, f_prev, tau_last, tau_ws, tau_ledger;
  Eigen::VectorXd p_force, p_contact;  // contact power per unit force: force-task / other contacts
  double b_sigma_free = 0.0, b_phi_free = 0.0, rate_floor = 0.0;
  // Storage bookkeeping (README.md, "Storage of the scaled tasks"): beta gamma S of the last
  // cycle, and what the tank pays this cycle so that H moves exactly as its rate says.
  double prev_scaled_s = 0.0, prev_bg = 1.0, storage_correction = 0.0;
  TankCoefficients valves_prev;  // the last cycle's valves (their reopening is rate limited)
  bool have_prev_storage = false;
  // Port energy (README.md, "Port energy"): the joint positions when the last torque was sent,
  // that torque as the ledger knows it, and the energy the ledger counted for it.
  Eigen::VectorXd q_sent, tau_measured;
  double counted = 0.0, port_correction = 0.0, t_prev = 0.0;
  bool have_port = false, have_t = false, have_measured = false;
  // The check of sym(Lambda Kp) (Sec. V-A): J^+ of the rows entering S, Lambda Kp, its solver.
  Eigen::MatrixXd Jp, MJp, sym;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig;
  std::vector<int> srows;
  int cycles_to_check = 0;
  long fault_cycles = 0;  // FaultInjection::fail_qp_every
  // The fallback's damping per joint, capped for the sampled loop (README.md, "Fallback").
  Eigen::MatrixXd Minv;
  Eigen::VectorXd damping;
  Eigen::Matrix<double, 6, Eigen::Dynamic> Tw;  // weighted force generator of a force task
  std::vector<Vector6> twist;                   // per contact, local twist
};

namespace {
// Right-hand sides of the tank stage, one column each, solved by J^+ together (eq. 16-18):
enum Column {
  kE,              // e (task rows): S = 1/2 (J^+ e)^T M (J^+ Kp e) (eq. 18)
  kKpE,            // Kp e (task rows): S and the spring power xdot^T Lambda Kp e
  kEdot,           // edot (task rows): Sdot's edot^T Lambda Kp e
  kKdEdot,         // Kd edot (task rows): damping power xdot^T Lambda Kd edot
  kFeedForward,    // xddot* - Jdot v (task rows): xdot^T Lambda (xddot* - Jdot v)
  kTaskRate,       // xdot = J v (task rows): the balance layer's damping -D xdot (README.md)
  kReferenceRate,  // xdot* (task rows): the references' own power -xdot*^T Lambda (xddot* - Jdot v)
  kContactLaw,     // the support contacts' law, unscaled (their rows): its power is in B_phi
  kColumns
};
}  // namespace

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
  s.contact_row.assign(contacts_.size(), -1);
  s.srows.reserve(s.Lmax);
  s.Jp = s.MJp = Eigen::MatrixXd::Zero(nv, s.Lmax);
  s.sym = Eigen::MatrixXd::Zero(s.Lmax, s.Lmax);
  s.Minv = Eigen::MatrixXd::Zero(nv, nv);
  s.damping = Eigen::VectorXd::Zero(model_.nj);
  s.eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(s.Lmax);
  s.cycles_to_check = 0;
  s.layout.reserve(tasks_.size() + contacts_.size());
  s.layout_prev.reserve(tasks_.size() + contacts_.size());
  s.K = s.M_prev = Eigen::MatrixXd::Zero(nv, nv);
  s.llt = s.llt_prev = Eigen::MatrixXd::Zero(nv, nv);
  s.X = Eigen::MatrixXd::Zero(s.Lmax, kColumns);
  s.JtWX = s.U = Eigen::MatrixXd::Zero(nv, kColumns);
  s.G = Eigen::MatrixXd::Zero(nv, nf_);
  s.J6 = Matrix6X::Zero(6, nv);
  s.Mv = s.tmp = Eigen::VectorXd::Zero(nv);
  int max_forces = 0;
  for (auto& c : contacts_) max_forces = std::max(max_forces, c->numForces());
  s.Tw = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, max_forces);
  s.f_prev = s.p_force = s.p_contact = Eigen::VectorXd::Zero(nf_);
  s.tau_last = s.tau_ws = s.tau_ledger = s.q_sent = s.tau_measured =
      Eigen::VectorXd::Zero(model_.nj);
  s.twist.assign(contacts_.size(), Vector6::Zero());

  const int n = nv + nf_;
  int m = model_.nj + 2;  // torque rows, contact rows, two passivity rows
  for (auto& c : contacts_) m += c->numRows();
  problem_.H = Eigen::MatrixXd::Zero(n, n);
  problem_.g = Eigen::VectorXd::Zero(n);
  // Equalities: the floating-base rows of eq. 2, and in constraint mode 6 rows per contact slot
  // (its acceleration, eq. 8, while in the QP; its wrench T f = 0 while inactive), so that the
  // QP's size never changes with the contact set.
  const int n_eq = 6 + (settings_.contact_mode == ContactMode::Constraint
                            ? 6 * static_cast<int>(contacts_.size())
                            : 0);
  problem_.A = Eigen::MatrixXd::Zero(n_eq, n);
  problem_.b = Eigen::VectorXd::Zero(n_eq);
  problem_.C = Eigen::MatrixXd::Zero(m, n);
  problem_.l = Eigen::VectorXd::Zero(m);
  problem_.u = Eigen::VectorXd::Zero(m);
  problem_.x_lo = Eigen::VectorXd::Constant(n, -qp::kInf);
  problem_.x_hi = Eigen::VectorXd::Constant(n, qp::kInf);
  for (int k = 0; k < nf_ / 3; ++k) problem_.x_lo[nv + 3 * k + 2] = 0.0;  // f_z >= 0
  solver_.resize(n, n_eq, m, true);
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
  // The support contacts first: active, without a force task. They are the contacts of eq. 41,
  // never scaled (a constraint in constraint mode). A contact with a force task is the
  // Cartesian force-contact task (Table I: a cost task, eq. 25), and a contact being released is
  // leaving: their rows are tasks like the others (scaled, in S).
  const bool contacts_in_cost = settings_.contact_mode == ContactMode::Cost;
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    s.contact_row[k] = isSupport(k) ? L : -1;
    if (s.contact_row[k] >= 0)
      add(contacts_[k]->motionTask(), static_cast<int>(tasks_.size() + k), contacts_in_cost);
  }
  s.L_contacts = L;
  for (std::size_t k = 0; k < contacts_.size(); ++k)
    if (contacts_[k]->inQp() && s.contact_row[k] < 0)
      add(contacts_[k]->motionTask(), static_cast<int>(tasks_.size() + k), true);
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

bool Controller::isSupport(std::size_t k) const {
  if (contacts_[k]->state() != Contact::State::Active) return false;
  for (std::size_t i = 0; i < force_tasks_.size(); ++i)
    if (force_active_[i] && force_tasks_[i]->contact() == static_cast<int>(k)) return false;
  return true;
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

void Controller::setMeasuredTorque(const Eigen::Ref<const Eigen::VectorXd>& tau) {
  if (!allocated_) allocate();
  Stack& s = *stack_;
  s.have_measured = tau.size() == model_.nj && tau.allFinite();
  if (s.have_measured) s.tau_measured = tau;
}

void Controller::settlePort(double t, const Eigen::VectorXd& q) {
  Stack& s = *stack_;
  const int nj = model_.nj;
  // The torque sent last acted from the state it answered to this one (a zero-order hold, over
  // one plant step or more when states were skipped): it delivered exactly tau^T (q_k - q_j)
  // (eq. 11 integrated), tau the torque the plant applied: its joint torque sensors' when they
  // are read (the actuators delay and filter the command), else the command. The ledger
  // counted qdot_j^T tau dt for it; the tank settles the rest.
  const bool measured = settings_.port_torque == PortTorque::Measured && s.have_measured;
  s.port_correction = 0.0;
  if (s.have_port)
    s.port_correction =
        s.counted - (measured ? s.tau_measured : s.tau_ledger).dot(q.tail(nj) - s.q_sent);
  s.have_measured = false;  // one reading per state
  out_.tank.dt = s.have_t && t > s.t_prev ? t - s.t_prev : settings_.dt;
  s.t_prev = t;
  s.have_t = true;
}

void Controller::tankStage(int L, const Eigen::VectorXd& v, double dt) {
  Stack& s = *stack_;
  TankTelemetry& tm = out_.tank;
  const Eigen::MatrixXd& M = data_.M;
  const bool passive = settings_.mode == ControllerMode::Passive;
  const int Lc = s.L_contacts;
  // Weighted pseudo-inverse J^+ = (J^T W J)^-1 J^T W (eq. 16 with the QP's weights).
  weightedNormal(L, s.K);
  s.llt.triangularView<Eigen::Lower>() = s.K;
  choleskyLower(s.llt, s.tmp);
  // The right-hand sides (enum Column); the contact rows are not tasks of the storage: their
  // law enters the QP unscaled (eq. 41), so its power is an uncontrollable flow (B_phi).
  auto task_rows = [&](int col) { return s.X.col(col).segment(Lc, L - Lc); };
  auto contact_rows = [&](int col) { return s.X.col(col).head(Lc); };
  task_rows(kE) = s.e.segment(Lc, L - Lc);
  task_rows(kKpE) = s.kp.segment(Lc, L - Lc).cwiseProduct(s.e.segment(Lc, L - Lc));
  task_rows(kEdot) = s.e_dot.segment(Lc, L - Lc);
  task_rows(kKdEdot) = s.kd.segment(Lc, L - Lc).cwiseProduct(s.e_dot.segment(Lc, L - Lc));
  task_rows(kFeedForward) = s.xdd.segment(Lc, L - Lc) - s.drift.segment(Lc, L - Lc);
  task_rows(kTaskRate) = s.e_dot.segment(Lc, L - Lc) + s.xd.segment(Lc, L - Lc);
  task_rows(kReferenceRate) = s.xd.segment(Lc, L - Lc);
  task_rows(kContactLaw).setZero();
  for (int col = 0; col < kColumns; ++col)
    if (col != kContactLaw) contact_rows(col).setZero();
  // cost mode: the contact's PD law; constraint mode: J_c a = -Jdot_c v (eq. 8)
  if (settings_.contact_mode == ContactMode::Cost)
    contact_rows(kContactLaw) = s.o.head(Lc);
  else
    contact_rows(kContactLaw) = -s.drift.head(Lc);
  weightedTransposeProduct(L, s.Jw, s.X, s.U);
  choleskySolveInPlace(s.llt, s.U);
  s.Mv.noalias() = M * v;
  // Bilinear forms x^T Lambda y = (J^+ x)^T M (J^+ y) (eq. 17), with J^+ xdot = v (eq. 16).
  s.tmp.noalias() = M * s.U.col(kKpE);
  const double s_paper = 0.5 * s.U.col(kE).dot(s.tmp);          // eq. 18
  const double edot_kp_e = s.U.col(kEdot).dot(s.tmp);           // edot^T Lambda Kp e
  const double spring = s.Mv.dot(s.U.col(kKpE));                // xdot^T Lambda Kp e
  const double damping = s.Mv.dot(s.U.col(kKdEdot));            // xdot^T Lambda Kd edot
  const double inertial = s.Mv.dot(s.U.col(kFeedForward));      // xdot^T Lambda (xddot* - Jdot v)
  const double task_rate_power = s.Mv.dot(s.U.col(kTaskRate));  // xdot^T Lambda xdot
  const double contact_power = s.Mv.dot(s.U.col(kContactLaw));  // xdot^T Lambda o_c
  // What B_sigma is when every task tracks its reference exactly (e = edot = 0): the power the
  // references draw by themselves, the threshold's part with PowerLimit::Reference (ref. [12]).
  s.tmp.noalias() = M * s.U.col(kReferenceRate);
  tm.b_reference = -s.tmp.dot(s.U.col(kFeedForward));
  // 1/2 e^T Lambda_dot Kp e by finite differences of Lambda over the measured time since the
  // last state (same tasks): S with this cycle's errors and the last cycle's Lambda.
  double lambda_dot = 0.0;
  if (L == s.L_prev && s.layout == s.layout_prev) {
    weightedTransposeProduct(L, s.Jw_prev, s.X.leftCols<2>(), s.JtWX.leftCols<2>());
    choleskySolveInPlace(s.llt_prev, s.JtWX.leftCols<2>());
    s.tmp.noalias() = s.M_prev * s.JtWX.col(kKpE);
    lambda_dot = (s_paper - 0.5 * s.JtWX.col(kE).dot(s.tmp)) / dt;
  }
  // The storage S >= 0 (README.md, "The storage"): eq. 18's S where it is positive, else 0;
  // the tank pays the rest through the storage correction. (The test-only defect flips it.)
  tm.s_paper = s_paper;
  const double sign = settings_.fault.flip_storage_sign ? -1.0 : 1.0;
  const double s_now = sign * std::max(0.0, s_paper);
  const double s_rate = s_paper > 0.0 ? sign * (edot_kp_e + lambda_dot) : 0.0;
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
  tm.s = s_now;
  tm.lambda_dot_term = lambda_dot;
  tm.s_dot = s_rate;
  // eq. 25 without the force term: the tasks' power -xdot^T Lambda o_t less Sdot (README.md)
  s.b_sigma_free = damping + spring - inertial - tm.s_dot;
  // eq. 26 without the contact forces, plus the unscaled contact law's power, less what the
  // balance layer's damping takes: (1 - bg) D xdot^T Lambda xdot (README.md, "Balance layer").
  const double layer = passive ? settings_.balance_damping * task_rate_power : 0.0;
  const double b_phi_base = v.dot(data_.nle) + contact_power;
  s.b_phi_free = b_phi_base - (1.0 - s.prev_bg) * layer;
  // The valves are set with the previous cycle's forces and valves (the QP has not chosen this
  // cycle's).
  tm.b_sigma = s.b_sigma_free + s.p_force.dot(s.f_prev);
  tm.b_phi = s.b_phi_free - s.p_contact.dot(s.f_prev);
  TankCoefficients c;  // classic: no tank, beta gamma = 1 (README.md, "Classic mode")
  tm.p_low = tank_.powerThreshold(tm.b_reference);
  if (passive) {
    c = tank_.coefficients(tm.b_sigma, tm.b_phi, tm.p_low);
    if (s.have_prev_storage) c = tank_.limitReopening(c, s.valves_prev, dt);
  }
  // The QP applies the tasks scaled by beta gamma (eq. 31): the springs it applies store
  // beta gamma S. The tank pays (or receives) the change of that storage the rate beta gamma
  // Sdot does not account for: a change of beta gamma, of the task set or of a gain, and the
  // discretisation remainder, so that H = beta gamma S + E_tank moves by exactly Hdot dt.
  // Re-engaging the scaled springs costs (bg - bg_prev) S: beta gamma rises no faster than
  // the tank above E_min can pay for it (the storage valve, README.md).
  if (passive && s.have_prev_storage && c.beta * c.gamma > s.prev_bg && s_now > 0.0) {
    const double available =
        std::max(0.0, tank_.energy() + s.port_correction - tank_.parameters().e_min -
                          tank_.parameters().reserve);
    const double bg_max = s.prev_bg + available / s_now;
    if (c.beta * c.gamma > bg_max && c.beta > 0.0) c.gamma = bg_max / c.beta;
  }
  tm.alpha = c.alpha;
  tm.beta = c.beta;
  tm.gamma = c.gamma;
  const double bg_now = c.beta * c.gamma;
  s.b_phi_free = b_phi_base - (1.0 - bg_now) * layer;
  tm.b_phi = s.b_phi_free - s.p_contact.dot(s.f_prev);
  tm.first_cycle = !s.have_prev_storage;
  if (tm.first_cycle) tm.storage_initial = bg_now * s_now + tank_.energy();
  s.storage_correction = passive && s.have_prev_storage
                             ? bg_now * tm.s_dot * settings_.dt - (bg_now * s_now - s.prev_scaled_s)
                             : 0.0;
  tm.storage_correction = s.storage_correction;
  tm.port_correction = passive ? s.port_correction : 0.0;
  s.rate_floor = admissible(-qp::kInf);
  tm.energy_rate = passive ? admissible(EnergyTank::rate(c, tm.b_sigma, tm.b_phi)) : 0.0;
  tm.h_dot = bg_now * tm.s_dot + tm.energy_rate;  // eq. 33 (re-evaluated after the QP)

  // Keep this cycle's matrices for the next Lambda_dot.
  s.Jw_prev.topRows(s.L_dense) = s.Jw.topRows(s.L_dense);
  s.llt_prev.swap(s.llt);  // O(1); s.llt is refactored next cycle
  s.M_prev = M;
  s.L_prev = L;
  s.layout_prev = s.layout;
}

double Controller::admissible(double rate) const {
  // The tank's rate over the cycle with this cycle's corrections, above E_min + reserve; the
  // port correction (a debt) never forces the QP to take energy from the robot (README.md).
  const TankTelemetry& tm = out_.tank;
  return tank_.admissibleRate(rate, settings_.dt, stack_->storage_correction + tm.port_correction,
                              tank_.parameters().reserve, tm.port_correction);
}

void Controller::buildQp(int L, const Eigen::VectorXd& v, double dt) {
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
  // The contact rows are not scaled (eq. 41 keeps J_c a = -Jdot_c v; in cost mode the same
  // rows with their PD law): beta gamma scales the tasks only.
  // The tasks' law is bg o + (1 - bg) (-D xdot): below bg = 1 the balance layer's damping
  // takes over what the tank cannot pay (README.md, "Balance layer").
  const int Lc = s.L_contacts, Lt = L - Lc;
  s.wo.head(L) = s.w_cost.head(L).cwiseProduct(s.o.head(L));
  s.wo.segment(Lc, Lt) *= scale;
  if (passive && scale < 1.0 && settings_.balance_damping > 0.0)
    s.wo.segment(Lc, Lt).noalias() -=
        ((1.0 - scale) * settings_.balance_damping) *
        s.w_cost.segment(Lc, Lt).cwiseProduct(s.e_dot.segment(Lc, Lt) + s.xd.segment(Lc, Lt));
  P.g.head(nv).noalias() = s.J.topRows(s.L_dense).transpose() * s.wo.head(s.L_dense);
  for (int r = s.L_dense; r < L; ++r) P.g[s.sel[r]] += s.wo[r];
  P.g.head(nv) *= -1.0;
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
    const Vector6 o_f = ft.update(dt);  // eq. 6, over the measured time since the last state
    const int off = nv + force_offset_[ft.contact()], nc = c.numForces();
    const Eigen::MatrixXd& T = c.generator();
    const Vector6 wm = ft.weight() * ft.mask();
    s.Tw.leftCols(nc) = wm.asDiagonal() * T;
    P.H.block(off, off, nc, nc).noalias() += T.transpose() * s.Tw.leftCols(nc);
    P.g.segment(off, nc).noalias() -= scale * (T.transpose() * wm.cwiseProduct(o_f));
  }

  // Floating-base rows of eq. 2: M_u a - (J_c^T T)_u f = -h_u.
  P.A.topLeftCorner(6, nv) = M.topRows<6>();
  P.A.topRightCorner(6, nf_) = -s.G.topRows<6>();
  P.b.head<6>() = -h.head<6>();
  // Constraint mode (eq. 8): J_c a = -Jdot_c v for each support contact; the slot of any
  // other contact holds zero rows (redundant, which the QP's elimination sets aside).
  if (settings_.contact_mode == ContactMode::Constraint) {
    for (std::size_t k = 0; k < contacts_.size(); ++k) {
      const int r0 = 6 + 6 * static_cast<int>(k), sr = s.contact_row[k];
      P.A.middleRows(r0, 6).setZero();
      P.b.segment<6>(r0).setZero();
      if (sr >= 0) {
        P.A.block(r0, 0, 6, nv) = s.J.middleRows(sr, 6);
        P.b.segment<6>(r0) = -s.drift.segment<6>(sr);
      }
    }
  }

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
  const bool rows = passive && !settings_.fault.drop_passivity_rows;
  P.u[row] =
      rows ? -qdot.dot(h.tail(nj)) - bg * tm.s_dot - open * (bg * s.b_sigma_free - s.b_phi_free)
           : qp::kInf;
  P.u[row + 1] = rows ? -qdot.dot(h.tail(nj)) - bg * tm.s_dot - s.rate_floor : qp::kInf;
}

void Controller::fallback(const Eigen::VectorXd& v) {
  Stack& s = *stack_;
  TankTelemetry& tm = out_.tank;
  const int nj = model_.nj;
  const auto qdot = v.tail(nj);
  auto clamp = [&](Eigen::VectorXd& tau) {
    tau = tau.cwiseMax(-model_.effort_limit).cwiseMin(model_.effort_limit);
  };
  // Joint damping D_j = min(D, 1 / (2 dt (M^-1)_jj)): a damping torque held over the step
  // slows a joint without reversing it (D dt / I_eff <= 1/2), so that it delivers no energy in
  // the sampled loop; the grippers and wrists are light enough to need the cap. M^-1 from the
  // Cholesky factor of M (this cycle's, when the dynamics were computed; fallback cycles only).
  s.Minv = data_.M;
  choleskyLower(s.Minv, s.tmp);
  s.Minv.triangularView<Eigen::StrictlyUpper>().setZero();
  s.K.setIdentity();                                        // K is rebuilt at the next tank stage
  s.Minv.triangularView<Eigen::Lower>().solveInPlace(s.K);  // K = L^-1
  for (int j = 0; j < nj; ++j) {
    const double minv_jj = s.K.col(6 + j).squaredNorm();  // (L^-T L^-1)_jj
    s.damping[j] = std::min(settings_.fallback_damping, 0.5 / (settings_.dt * minv_jj));
  }
  // The candidate: the last good torque (or gravity and velocity terms as if the base were
  // fixed) minus joint damping.
  if (have_last_tau_)
    out_.tau = s.tau_last;
  else
    out_.tau = data_.nle.tail(nj);
  out_.tau -= s.damping.cwiseProduct(qdot);
  clamp(out_.tau);
  if (settings_.mode != ControllerMode::Passive) return;
  // Passive (README.md, "Fallback"): no task spring is applied this cycle, so beta gamma = 0
  // and their storage returns to the tank; the candidate is sent only if the tank can pay the
  // energy it delivers over the cycle, else pure joint damping, whose power -D |qdot|^2 <= 0.
  tm.gamma = 0.0;
  s.storage_correction = s.have_prev_storage ? s.prev_scaled_s : 0.0;
  tm.storage_correction = s.storage_correction;
  const double offset = s.storage_correction + tm.port_correction;
  const double floor = std::min(tank_.energy(), tank_.parameters().e_min);
  if (tank_.energy() + offset - qdot.dot(out_.tau) * settings_.dt < floor) {
    out_.tau = -s.damping.cwiseProduct(qdot);
    clamp(out_.tau);
  }
  tm.energy_rate = tank_.admissibleRate(-qdot.dot(out_.tau), settings_.dt, offset);
  tm.h_dot = tm.energy_rate;  // beta gamma = 0: Hdot = dE <= -qdot^T tau
}

const ControllerOutput& Controller::step(double t, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& v) {
  if (!allocated_) allocate();
  Stack& s = *stack_;
  const auto t0 = Clock::now();
  out_.t = t;
  if (!dynamics::checkState(model_, q, v).empty()) {  // wrong size, NaN, bad quaternion
    // The last good torque is held; the ledger settles what it delivers at the next good state.
    out_.status = StepStatus::BadState;
    if (have_last_tau_) out_.tau = s.tau_last;
    return out_;
  }
  for (auto& c : contacts_) c->update(t);
  settlePort(t, q);
  const double dt = out_.tank.dt;

  computeCycleTerms(model_, data_, q, v);
  contactJacobians();
  const int L = stackTasks(q, v);
  const auto t1 = Clock::now();

  tankStage(L, v, dt);
  if (settings_.storage_check_period > 0 && --s.cycles_to_check <= 0) {
    s.cycles_to_check = settings_.storage_check_period;
    checkLambdaKpPositivity();
  }
  const auto t2 = Clock::now();

  buildQp(L, v, dt);
  const auto t3 = Clock::now();

  qp::Settings qs = settings_.qp;
  qs.warm_start = warm_ && settings_.qp_warm_start;
  const qp::Status status = solver_.solve(problem_, qs);
  const auto t4 = Clock::now();
  out_.qp_status = status;
  out_.qp_iterations = solver_.result().iterations;

  const int nv = model_.nv, nj = model_.nj;
  bool ok = status == qp::Status::Optimal;
  if (settings_.fault.fail_qp_every > 0 && ++s.fault_cycles % settings_.fault.fail_qp_every == 0)
    ok = false;  // test-only (FaultInjection)
  if (ok) {
    const Eigen::VectorXd& y = solver_.result().x;
    out_.a = y.head(nv);
    out_.forces = y.tail(nf_);
    out_.contact_residual = 0.0;
    for (std::size_t k = 0; k < contacts_.size(); ++k)
      if (const int r = s.contact_row[k]; r >= 0)
        for (int i = 0; i < 6; ++i)
          out_.contact_residual = std::max(out_.contact_residual,
                                           std::abs(s.J.row(r + i).dot(out_.a) + s.drift[r + i]));
    // tau from eq. 2.
    s.tau_ws.noalias() = data_.M.bottomRows(nj) * out_.a;
    s.tau_ws += data_.nle.tail(nj);
    s.tau_ws.noalias() -= s.G.bottomRows(nj) * out_.forces;
    ok = s.tau_ws.allFinite();
  }
  if (ok) {
    s.tau_ledger = s.tau_ws.cwiseMax(-model_.effort_limit).cwiseMin(model_.effort_limit);
    out_.tau = s.tau_ledger;
    if (settings_.fault.torque_scale != 1.0) {  // test-only: the ledger does not see it
      out_.tau = settings_.fault.torque_scale * s.tau_ws;
      out_.tau = out_.tau.cwiseMax(-model_.effort_limit).cwiseMin(model_.effort_limit);
    }
    s.tau_last = out_.tau;
    s.f_prev = out_.forces;
    have_last_tau_ = true;
    warm_ = true;
    out_.status = StepStatus::Ok;
  } else {
    fallback(v);
    s.tau_ledger = out_.tau;
    warm_ = false;
    out_.status = StepStatus::Fallback;
  }
  account(ok, v);
  // eq. 35: H + kinetic (1/2 v^T M v, with this cycle's M v) + potential (-m g^T com) energy.
  TankTelemetry& tm = out_.tank;
  tm.h_ext = tm.h + 0.5 * v.dot(s.Mv) - model_.total_mass * model_.gravity.dot(data_.com);
  s.q_sent = q.tail(nj);
  s.have_port = true;

  const auto t5 = Clock::now();
  auto us = [](auto a, auto b) { return std::chrono::duration<double, std::micro>(b - a).count(); };
  out_.timings = {us(t0, t1), us(t1, t2), us(t2, t3), us(t3, t4), us(t0, t5)};
  return out_;
}

void Controller::account(bool ok, const Eigen::VectorXd& v) {
  Stack& s = *stack_;
  TankTelemetry& tm = out_.tank;
  const bool passive = settings_.mode == ControllerMode::Passive;
  const auto qdot = v.tail(model_.nj);
  const double offset = s.storage_correction + tm.port_correction;
  // Tank bookkeeping with the forces and torque actually chosen (eq. 25-27, 33).
  if (ok) {
    tm.b_sigma = s.b_sigma_free + s.p_force.dot(out_.forces);
    tm.b_phi = s.b_phi_free - s.p_contact.dot(out_.forces);
    if (passive) {
      const TankCoefficients c{tm.alpha, tm.beta, tm.gamma};
      tm.energy_rate = admissible(EnergyTank::rate(c, tm.b_sigma, tm.b_phi));
    }
    tm.h_dot = tm.beta * tm.gamma * tm.s_dot + tm.energy_rate;
  }
  // Classic mode has no tank: its energy stays where it is (E_init from the start).
  if (passive && !settings_.fault.skip_tank_integration)
    tank_.integrate(tm.energy_rate, settings_.dt, offset);
  tm.energy = tank_.energy();
  tm.port_power = -qdot.dot(out_.tau);
  // What the ledger counts as delivered by its torque over the next interval (settlePort).
  s.counted = qdot.dot(s.tau_ledger) * settings_.dt;
  s.prev_bg = tm.beta * tm.gamma;
  s.valves_prev = TankCoefficients{tm.alpha, tm.beta, tm.gamma};
  s.prev_scaled_s = s.prev_bg * tm.s;
  s.have_prev_storage = true;
  tm.h = s.prev_scaled_s + tm.energy;  // the storage of the scaled tasks plus the tank
}

double Controller::checkLambdaKpPositivity() {
  if (!stack_ || stack_->L_prev == 0) return 0.0;
  Stack& s = *stack_;
  const int L = s.L_prev;
  // The rows whose springs enter S: the tasks' rows with Kp > 0 (not the contacts, not the
  // angular momentum, whose gain acts on edot).
  s.srows.clear();
  for (int r = s.L_contacts; r < L; ++r)
    if (s.kp[r] > 0.0) s.srows.push_back(r);
  const int n = static_cast<int>(s.srows.size());
  if (n == 0) return 0.0;
  // J^+ columns of those rows: K^-1 (W J)^T e_r, with K's factor of this cycle (llt_prev).
  for (int i = 0; i < n; ++i) {
    const int r = s.srows[i];
    if (r < s.L_dense) {
      s.Jp.col(i) = s.Jw.row(r).transpose();
    } else {
      s.Jp.col(i).setZero();
      s.Jp(s.sel[r], i) = s.w[r];
    }
  }
  choleskySolveInPlace(s.llt_prev, s.Jp.leftCols(n));
  s.MJp.leftCols(n).noalias() = data_.M * s.Jp.leftCols(n);
  // sym(Lambda Kp) with Lambda = J^+T M J^+ (eq. 17); padded with a positive diagonal to the
  // solver's fixed size (so that it never reallocates): the padding adds eigenvalues above
  // every real one and leaves the smallest unchanged.
  auto B = s.sym.topLeftCorner(n, n);
  B.noalias() = s.Jp.leftCols(n).transpose() * s.MJp.leftCols(n);
  double pad = 1.0;
  for (int i = 0; i < n; ++i) {
    const double ki = s.kp[s.srows[i]];
    for (int j = 0; j < i; ++j) {
      const double v = 0.5 * B(i, j) * (ki + s.kp[s.srows[j]]);
      B(i, j) = B(j, i) = v;
    }
    B(i, i) *= ki;
    pad += std::abs(B(i, i));
  }
  s.sym.bottomRightCorner(s.Lmax - n, s.Lmax - n).setZero();
  s.sym.topRightCorner(n, s.Lmax - n).setZero();
  s.sym.bottomLeftCorner(s.Lmax - n, n).setZero();
  s.sym.diagonal().tail(s.Lmax - n).setConstant(pad);
  s.eig.compute(s.sym, Eigen::EigenvaluesOnly);
  const double min_eig = s.eig.eigenvalues()[0];
  out_.tank.lambda_kp_min_eig = min_eig;
  return min_eig;
}

}  // namespace passid::wbc
