# passid controller defaults for TALOS: the paper's Tables I (weights) and II (gains), the
# energy tank of Sec. VI, and the contacts. Every value can be changed; see README.md.

mode: passive            # passive (tank + passivity constraint, eq. 41) | classic (eq. 8)
contact_mode: cost       # cost: contacts as weighted motion tasks (Table I) | constraint (eq. 8)
port_torque: measured    # what the port settlement books as delivered: measured (joint torque sensors) | commanded
state_source: estimator  # the floating base: estimator (IMU, encoders, feet F/T; components/estimation) | ground_truth (the plant's)
dt: 0.001                # s, control period
force_regularisation: 1.0e-5         # weight of ||f||^2, keeps the QP strictly convex
acceleration_regularisation: 1.0e-8  # weight of ||a||^2
fallback_damping: 5.0                # N.m.s/rad, damping of the fallback torque
balance_damping: 100.0  # 1/s, D of the balance layer: (1 - beta gamma)(-D xdot) (README.md)
qp_warm_start: false     # cold solves are faster on the force scenario's QPs (BM_QpRecorded); the walks set true (BM_QpRecordedWalk)

tank:
  e_max: 5.0      # J
  e_min: 0.1      # J
  p_low: -1.0     # W
  e_init: 3.0     # J
  energy_band: 0.1  # J, width of the smooth valve transitions
  power_band: 0.1   # W

# Foot soles: the rectangle x in [-0.11, 0.10], y in [-0.069, 0.069] (config/robots/talos).
# The tool tip: a 2 cm square on the tip face of the cylinder held in the left gripper.
contacts:
  - name: left_foot
    frame: left_sole_link
    vertices: [[0.10, 0.069, 0.0], [-0.11, 0.069, 0.0], [-0.11, -0.069, 0.0], [0.10, -0.069, 0.0]]
    mu: 0.3
    min_normal_force: 5.0
    max_normal_force: 1500.0
    weight: 100.0        # Table I: feet contacts
    kp: 30.0             # Table II: 6 x [30], kd = 2 sqrt(kp)
    active: true
  - name: right_foot
    frame: right_sole_link
    vertices: [[0.10, 0.069, 0.0], [-0.11, 0.069, 0.0], [-0.11, -0.069, 0.0], [0.10, -0.069, 0.0]]
    mu: 0.3
    min_normal_force: 5.0
    max_normal_force: 1500.0
    weight: 100.0
    kp: 30.0
    active: true
  - name: hand
    frame: left_tool_tip_link
    vertices: [[0.01, 0.01, 0.0], [-0.01, 0.01, 0.0], [-0.01, -0.01, 0.0], [0.01, -0.01, 0.0]]
    mu: 0.3
    min_normal_force: 0.0
    max_normal_force: 100.0
    weight: 10.0
    kp: 30.0
    active: false

tasks:
  - name: com
    type: com
    weight: 50.0               # Table I
    kp: [50.0, 50.0, 50.0]     # Table II
    kd: [5.0, 5.0, 5.0]
  - name: waist
    type: se3
    frame: base_link
    weight: 1.0
    kp: 100.0                  # 3 x [100] on the orientation
    kd: 20.0                   # 2 sqrt(kp)
    mask: [0, 0, 0, 1, 1, 1]
  - name: posture
    type: posture
    weight: 0.1
    kp: 80.0                   # 32 x [80]
    kd: 17.8885                # 2 sqrt(80)
  - name: angular_momentum
    type: angular_momentum
    weight: 0.02
    kp: 10.0                   # eq. 5's single gain
  - name: left_foot_motion     # feet tracking in single support (walk), off by default
    type: se3
    frame: left_sole_link
    weight: 100.0
    kp: 100.0
    kd: 5.0
    active: false
  - name: right_foot_motion
    type: se3
    frame: right_sole_link
    weight: 100.0
    kp: 100.0
    kd: 5.0
    active: false
  - name: hand_motion          # brings the tool to the block (force scenario), off by default
    type: se3
    frame: left_tool_tip_link
    weight: 10.0
    kp: 100.0
    kd: 20.0
    active: false

force_tasks:
  - name: hand_force
    contact: hand
    weight: 10.0               # Table I: Cartesian force-contact
    kp: 10.0                   # Table II: 6 x [10]
    ki: 5.0                    # 0.5 kp
    windup_limit: 20.0         # N (or N.m): |ki * integral| per component
    mask: [0, 0, 1, 0, 0, 0]   # the normal force only (the paper pushes along z)
    active: false

# The base estimator (state_source: estimator; components/estimation/README.md).
estimator:
  imu_frame: imu_link
  feet:                  # the F/T sensor (robot_description's name) and the sole frame of each foot
    - {sensor: left_ankle, frame: left_sole_link}
    - {sensor: right_ankle, frame: right_sole_link}
  contact_force_on: 60.0    # N, a foot touches down above it...
  contact_force_off: 30.0   # N, ...and lifts off below it (hysteresis)
  anchor_settle_time: 0.1   # s, a touched-down sole's anchor is refined meanwhile
  velocity_crossover: 5.0   # Hz: legs below, accelerometer above
  position_crossover: 1.0   # Hz
