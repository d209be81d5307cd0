// The passive inverse-dynamics whole-body controller (eq. 8, 41) with the global energy tank.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "passid/dynamics/data.hpp"
#include "passid/dynamics/model.hpp"
#include "passid/qp/solver.hpp"
#include "passid/wbc/contact.hpp"
#include "passid/wbc/energy_tank.hpp"
#include "passid/wbc/force_task.hpp"
#include "passid/wbc/tasks.hpp"

namespace passid::wbc {

enum class ControllerMode {
  Passive,  ///< tank-scaled task references and the passivity constraint (eq. 41)
  Classic,  ///< plain TSID (eq. 8): no scaling, no passivity constraint; tank only reported
};
/// Which torque the port settlement books as delivered (README.md, "Port energy").
enum class PortTorque {
  Measured,  ///< the joint torque sensors' (what the plant applied; the commanded one without them)
  Commanded,  ///< the torque the controller sent
};
enum class ContactMode {
  Cost,        ///< contact motion tasks in the cost with their weight (Table I, default)
  Constraint,  ///< contact accelerations as equality constraints (eq. 8, 41)
};

/// Test-only defects for the mutation tests of the passivity checks (tests/unit/passivity_
/// evidence): never set from a configuration file. Each one breaks the passivity argument in
/// a way the controller's own ledger does not see.
struct FaultInjection {
  double torque_scale = 1.0;           ///< the torque sent is scaled after the QP and the ledger
  bool drop_passivity_rows = false;    ///< the QP has no passivity constraint
  bool skip_tank_integration = false;  ///< the tank never changes
  bool flip_storage_sign = false;      ///< S is computed with the wrong sign
  int fail_qp_every = 0;  ///< not a defect: every N-th QP result is discarded (the fallback path)
  bool active() const {
    return torque_scale != 1.0 || drop_passivity_rows || skip_tank_integration ||
           flip_storage_sign || fail_qp_every > 0;
  }
};

struct ControllerSettings {
  ControllerMode mode = ControllerMode::Passive;
  ContactMode contact_mode = ContactMode::Cost;
  PortTorque port_torque = PortTorque::Measured;
  double dt = 1e-3;
  TankParameters tank;
  double force_regularisation = 1e-5;         ///< weight of ||f||^2 (keeps the QP strictly convex)
  double acceleration_regularisation = 1e-8;  ///< weight of ||a||^2
  double fallback_damping = 5.0;              ///< N.m.s/rad of the fallback torque
  /// 1/s: the balance layer (README.md): the tasks' law is bg o + (1 - bg)(-D xdot), so that
  /// what the tank cannot pay is damped instead of dropped. 0: the paper's bg o alone.
  double balance_damping = 100.0;
  bool qp_warm_start = false;  ///< seed each QP with the previous active set (slower here)
  /// Cycles between two evaluations of min eig sym(Lambda Kp) (Sec. V-A's condition for the
  /// paper's S; an eigen-decomposition), 0: never.
  int storage_check_period = 100;
  qp::Settings qp;
  FaultInjection fault;  ///< test-only (see FaultInjection)
};

enum class StepStatus {
  Ok,        ///< QP solved; tau is the QP's
  Fallback,  ///< QP failed (status in qp_status): a passive fallback torque (README.md)
  BadState,  ///< the state had a wrong size or a non-finite value: last good torque held
};
const char* to_string(StepStatus status);
const char* to_string(ControllerMode mode);

/// Every quantity of the tank stage, for telemetry (Sec. V).
struct TankTelemetry {
  double energy = 0.0;       ///< E_tank after this cycle
  double energy_rate = 0.0;  ///< dE_tank applied (eq. 27, limited to [E_min, E_max])
  double alpha = 0.0, beta = 1.0, gamma = 1.0;
  double b_sigma = 0.0, b_phi = 0.0;  ///< eq. 25, 26 (W)
  /// B_sigma with every task on its reference (e = edot = 0): -xdot*^T Lambda (xddot* - Jdot v)
  double b_reference = 0.0;
  double p_low = 0.0;  ///< W, eq. 28's threshold this cycle (TankParameters::power_limit)
  /// The storage's task potential S = max(0, eq. 18's S) and its rate (README.md, "The
  /// storage").
  double s = 0.0, s_dot = 0.0;
  double s_paper = 0.0;  ///< eq. 18's 1/2 e^T Lambda Kp e, negative when Lambda Kp is not PSD
  double lambda_dot_term = 0.0;  ///< 1/2 e^T Lambda_dot Kp e (finite differences)
  double h = 0.0, h_dot = 0.0;  ///< H = beta gamma S + E_tank, Hdot = beta gamma Sdot + dE (eq. 33)
  double storage_initial = 0.0;     ///< H before the first cycle (E_init + beta gamma S(0))
  double storage_correction = 0.0;  ///< J the tank paid (< 0) or got this cycle outside dE (README)
  /// J the tank paid (< 0) or got this cycle for the energy the last torque really delivered,
  /// tau^T (q_k - q_{k-1}), beyond what the ledger had counted (README.md, "Port energy").
  double port_correction = 0.0;
  double port_power = 0.0;         ///< -v^T N^T tau of the torque sent
  double h_ext = 0.0;              ///< H + kinetic + potential energy (eq. 35)
  double lambda_kp_min_eig = 0.0;  ///< min eigenvalue of sym(Lambda Kp), last check (Sec. V-A)
  double dt = 0.0;                 ///< measured time since the previous state [s]
  bool first_cycle = false;        ///< this controller's first computed cycle (storage_initial)
};

struct StepTimings {
  double dynamics_us = 0.0, tank_us = 0.0, build_us = 0.0, solve_us = 0.0, total_us = 0.0;
};

struct ControllerOutput {
  double t = 0.0;
  Eigen::VectorXd tau;     ///< nj joint torques
  Eigen::VectorXd a;       ///< nv accelerations of the QP
  Eigen::VectorXd forces;  ///< all contact slots' vertex forces (contact frames)
  StepStatus status = StepStatus::Ok;
  qp::Status qp_status = qp::Status::Optimal;
  /// max |J_c a + Jdot_c v| over the support contacts (m/s^2, rad/s^2): 0 to the QP's tolerance
  /// in constraint mode, the soft contacts' tracking residual in cost mode.
  double contact_residual = 0.0;
  int qp_iterations = 0;
  TankTelemetry tank;
  StepTimings timings;
};

class Controller {
 public:
  Controller(const dynamics::Model& model, const ControllerSettings& settings);
  ~Controller();

  // ---- Configuration (allocates; before the loop or between cycles) ----
  SE3Task& addSE3Task(const std::string& name, const std::string& frame);
  ComTask& addComTask(const std::string& name = "com");
  PostureTask& addPostureTask(const std::string& name = "posture");
  AngularMomentumTask& addAngularMomentumTask(const std::string& name = "angular_momentum");
  Contact& addContact(const ContactConfig& config);
  ForceTask& addForceTask(const std::string& name, const std::string& contact);

  // ---- Between cycles (no allocation) ----
  MotionTask* task(const std::string& name);
  Contact* contact(const std::string& name);
  ForceTask* forceTask(const std::string& name);
  void setTaskActive(const std::string& name, bool active);
  bool taskActive(const std::string& name) const;
  void setForceTaskActive(const std::string& name, bool active);
  bool forceTaskActive(const std::string& name) const {
    for (std::size_t i = 0; i < force_tasks_.size(); ++i)
      if (force_tasks_[i]->name() == name) return force_active_[i];
    return false;
  }
  /// Holds the contact at the frame's placement in configuration q.
  void activateContact(const std::string& name, const Eigen::VectorXd& q);
  void releaseContact(const std::string& name, double t, double duration);
  void setMode(ControllerMode mode) { settings_.mode = mode; }
  /// Test-only (the mutation tests): a defect the passivity checks must catch.
  void injectFault(const FaultInjection& fault) { settings_.fault = fault; }
  /// Sizes every workspace for the current tasks and contacts. step() does it on first use
  /// after a change of the task set; call it before the real-time loop so that no step
  /// allocates (buildControllerFromYaml* does).
  void prepare() {
    if (!allocated_) allocate();
  }
  const ControllerSettings& settings() const { return settings_; }
  EnergyTank& tank() { return tank_; }

  // ---- The control step (allocation-free in steady state) ----
  /// The joint torque sensors of the state the next step() answers (nj; the torque the plant
  /// applied over its last step). With port_torque Measured the settlement books it as what the
  /// last torque delivered; without a call (or a wrong size, a NaN) the commanded torque is.
  void setMeasuredTorque(const Eigen::Ref<const Eigen::VectorXd>& tau);
  const ControllerOutput& step(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v);
  const ControllerOutput& output() const { return out_; }
  const dynamics::Data& data() const { return data_; }
  const dynamics::Model& model() const { return model_; }
  /// The QP of the last step (for recording and benchmarks) and its result.
  const qp::Problem& lastProblem() const { return problem_; }
  const qp::Result& solverResult() const { return solver_.result(); }

  /// min eigenvalue of sym(Lambda Kp) over the rows of the last step's tasks that enter S
  /// (not the contacts, not the AM rows): the condition Sec. V-A needs for the paper's S.
  /// step() evaluates it every settings().storage_check_period cycles (allocation-free).
  double checkLambdaKpPositivity();

 private:
  struct Stack;
  template <typename T>
  T& adopt(std::unique_ptr<T> task);  // takes ownership of a new, active motion task
  void allocate();
  int stackTasks(const Eigen::VectorXd& q, const Eigen::VectorXd& v);
  bool isSupport(std::size_t k) const;  // active, no force task: an unscaled contact (eq. 41)
  void contactJacobians();
  void weightedNormal(int L, Eigen::Ref<Eigen::MatrixXd> K);  // J^T W J
  void weightedTransposeProduct(int L, const Eigen::MatrixXd& Jw,
                                const Eigen::Ref<const Eigen::MatrixXd>& X,
                                Eigen::Ref<Eigen::MatrixXd> out) const;  // J^T W X
  void settlePort(double t, const Eigen::VectorXd& q);
  void tankStage(int L, const Eigen::VectorXd& v, double dt);
  double admissible(double rate) const;  // EnergyTank::admissibleRate with this cycle's offsets
  void buildQp(int L, const Eigen::VectorXd& v, double dt);
  void fallback(const Eigen::VectorXd& v);
  void account(bool ok, const Eigen::VectorXd& v);

  const dynamics::Model& model_;
  ControllerSettings settings_;
  dynamics::Data data_;
  std::vector<std::unique_ptr<MotionTask>> tasks_;
  std::vector<bool> task_active_;
  std::vector<std::unique_ptr<Contact>> contacts_;
  std::vector<int> force_offset_;  // per contact, offset of its forces in f
  std::vector<std::unique_ptr<ForceTask>> force_tasks_;
  std::vector<bool> force_active_;
  EnergyTank tank_;
  qp::Solver solver_;
  qp::Problem problem_;
  ControllerOutput out_;
  std::unique_ptr<Stack> stack_;
  bool allocated_ = false, have_last_tau_ = false, warm_ = false;
  int nf_ = 0;
};

}  // namespace passid::wbc
