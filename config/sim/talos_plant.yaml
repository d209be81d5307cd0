# passid's Bullet plant of TALOS (sim_bridge, see README.md beside this file). Units SI.
robot:
  model: ../robots/talos/talos.yaml   # relative to this file; names the URDF and half-sitting

simulation:
  time_step: 0.001                   # s, fixed (1 kHz)
  gravity: [0.0, 0.0, -9.81]         # m/s^2, z up

solver:                              # btMultiBodyConstraintSolver (projected Gauss-Seidel)
  iterations: 30                     # PGS sweeps per step (20-50 stand TALOS well)
  erp2: 0.2                          # fraction of the penetration corrected per step
  split_impulse: false               # multibody contacts ignore it; off: rigid boxes use erp2 too
  friction_directions: 2             # two friction rows per contact point (a full pyramid)
  warm_starting_factor: 0.85         # Bullet's default
  residual_threshold: 0.0            # (m/s)^2; early PGS exit (0 = all iterations; see README)

contact:
  collision_margin: 0.002            # m, margin of the robot's and the world's boxes/cylinders
  robot_friction: 1.0                # Bullet multiplies both frictions: 1.0 lets the world's value rule
  restitution: 0.0

joints:
  default: {damping: 0.05, friction: 0.0}   # N.m.s/rad viscous, N.m Coulomb (small: the model has none)
  overrides: {}                      # joint name -> {damping, friction}
  position_limits: true              # mechanical stops at the URDF position limits

actuators:                           # how a command reaches the joint: ideal here (talos_plant_hw.yaml)
  delay_steps: 0                     # whole plant steps between a command and its application
  time_constant: 0.0                 # s, first-order lag of the produced torque (0: at once)

encoders:                            # what the joint sensors report: exact here
  counts_per_revolution: 0           # 0: exact positions; else multiples of 2 pi / counts
  velocity: exact                    # exact (the plant's) | differentiated (of the measured positions)
  velocity_cutoff: 0.0               # Hz, first-order low-pass of the difference (0: none)

world:
  ground: {enabled: true, height: 0.0, friction: 0.8, restitution: 0.0}
  bodies: []                         # boxes: {name, size, position, quaternion_xyzw, mass, friction, add_at, remove_at}

sensors:
  imu_frame: imu_link
  force_torque:                      # contact wrench on the subtree, at and in `frame`
    - {name: left_wrist, frame: wrist_left_ft_link, measured_subtree: wrist_left_ft_tool_link}
    - {name: right_wrist, frame: wrist_right_ft_link, measured_subtree: wrist_right_ft_tool_link}
    - {name: left_ankle, frame: left_sole_link, measured_subtree: leg_left_6_link}
    - {name: right_ankle, frame: right_sole_link, measured_subtree: leg_right_6_link}
  noise:                             # Gaussian: stddev, constant bias; all off by default
    seed: 1
    joint_position: {stddev: 0.0, bias: 0.0}          # rad
    joint_velocity: {stddev: 0.0, bias: 0.0}          # rad/s
    joint_torque: {stddev: 0.0, bias: 0.0}            # N.m
    imu_orientation: {stddev: 0.0, bias: 0.0}         # rad, per axis of a small rotation
    imu_angular_velocity: {stddev: 0.0, bias: 0.0}    # rad/s
    imu_linear_acceleration: {stddev: 0.0, bias: 0.0} # m/s^2
    ft_force: {stddev: 0.0, bias: 0.0}                # N
    ft_torque: {stddev: 0.0, bias: 0.0}               # N.m

fall_detection:
  base_height_min: 0.55              # m above the ground (half-sitting: 1.02 m)
  allowed_ground_links: [left_sole_link, right_sole_link, leg_left_6_link, leg_right_6_link, left_tool_link]
