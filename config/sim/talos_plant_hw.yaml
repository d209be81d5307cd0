# passid's Bullet plant of TALOS with the imperfections of a real one (sim_bridge/README.md,
# "Hardware profile"): a command delay and torque lag, joint friction, encoder resolution,
# differentiated joint velocities, sensor noise. The figures are assumptions of the order of a
# torque-controlled humanoid's (the reason is beside each), not measurements of TALOS. Units SI.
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
  default: {damping: 0.5, friction: 1.0}    # harmonic drives: a few N.m of Coulomb friction, some viscous loss
  overrides: {}                      # joint name -> {damping, friction}
  position_limits: true              # mechanical stops at the URDF position limits

actuators:                           # how a command reaches the joint
  delay_steps: 1                     # one 1 kHz bus cycle between the controller's command and the drives
  time_constant: 0.003               # s: a torque loop of about 50 Hz bandwidth (1 / (2 pi 50 Hz))

encoders:                            # what the joint sensors report
  counts_per_revolution: 524288      # a 19-bit absolute joint encoder (12 urad)
  velocity: differentiated           # drives estimate velocity from positions
  velocity_cutoff: 200.0             # Hz: filters the quantisation's steps, lags ~0.8 ms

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
  noise:                             # Gaussian: stddev, constant bias
    seed: 1
    joint_position: {stddev: 0.0, bias: 0.0}          # rad
    joint_velocity: {stddev: 0.0, bias: 0.0}          # rad/s
    joint_torque: {stddev: 0.5, bias: 0.0}            # N.m, a joint torque sensor's noise
    imu_orientation: {stddev: 0.002, bias: 0.0}       # rad, an industrial IMU's attitude noise
    imu_angular_velocity: {stddev: 0.005, bias: 0.001} # rad/s, gyro noise and a small bias
    imu_linear_acceleration: {stddev: 0.05, bias: 0.02} # m/s^2
    ft_force: {stddev: 0.5, bias: 0.0}                # N, a 6-axis F/T sensor's noise
    ft_torque: {stddev: 0.05, bias: 0.0}              # N.m

fall_detection:
  base_height_min: 0.55              # m above the ground (half-sitting: 1.02 m)
  allowed_ground_links: [left_sole_link, right_sole_link, leg_left_6_link, leg_right_6_link, left_tool_link]
