# force_contact on the plant with a real robot's imperfections (config/sim/talos_plant_hw.yaml:
# a 1-step command delay, a 3 ms torque lag, 1 N.m Coulomb + 0.5 N.m.s/rad joint friction,
# 19-bit encoders with 200 Hz filtered differentiated velocities, IMU and F/T noise), the
# controller on its base estimator (components/estimation). One controller gain changes for the
# hardware: the balance layer's damping D (components/wbc/README.md, "Balance layer"). Its
# passivity argument (the layer's power D v^T M v >= 0) holds when the torque acts on the
# velocity it was computed from; behind the actuator chain (about 5 ms from the state to the
# torque: delay, lag, velocity filter) a stiff damper chatters and delivers energy instead:
# with D = 100 1/s (the ideal plant's) and 50 the friction first drains the tank to its floor,
# the layer takes over and its debts take the tank below E_min (8,701 and 8,420 independent
# violations); with D = 20 and 10, none (tank min 0.21 and 0.25 J). D = 10 1/s keeps
# D x 5 ms = 0.05. Keys: README.md beside this file.
name: force_contact_hw
duration: 45.0                 # s

robot: ../robots/talos/talos.yaml

sim:
  config: ../sim/talos_plant_hw.yaml
  bodies:                      # added to the plant's world (keys: config/sim/README.md)
    - name: block
      # A 0.3 x 0.3 x 0.4 m box whose top face is square to the tool at half-sitting, 1 cm
      # beyond the tip: the robot "remains in the same configuration" (Sec. VI), the tool's
      # z axis is the face normal.
      size: [0.3, 0.3, 0.4]    # m, full sizes
      position: [0.2821, 0.5602, 0.3416]               # m, centre
      quaternion_xyzw: [0.11121, -0.19437, 0.10694, 0.96872]  # the tool tip's at half-sitting
      mass: 0.0                # static
      friction: 0.8
      restitution: 0.0
      add_at: 0.0
      remove_at: 32.3          # s, the paper's unplanned contact removal

controller:
  config: ../controller/talos.yaml   # Tables I/II; the keys below override it
  mode: passive                      # passive | classic
  balance_damping: 10.0              # 1/s, for the actuator chain (see the top)
  tank: {e_init: 3.0, e_max: 5.0, e_min: 0.1, p_low: -1.0}   # Sec. VI
  tasks:                             # merged by name into the controller file's tasks
    - {name: hand_motion, weight: 100.0}   # as the feet tracking (Table I): beats the posture
  contact_loss:                      # components/wbc/README.md, "Contact-loss detection"
    min_desired_force: 5.0           # N, armed only while the desired normal force is above
    force_fraction: 0.3              # lost when measured < max(floor, fraction * desired) ...
    force_floor: 2.0                 # N
    debounce: 0.05                   # s ... for this long
    max_normal_travel: 0.03          # m, or the tool went this far through the surface
  force_sensor:                      # wrist F/T -> contact wrench, before the force task sees it
    filter_time_constant: 0.02       # s, first-order low-pass (README: why the PI+ law needs it)
  response:                          # what the scenario does once the loss is detected
    release_duration: 0.1            # s, normal-force ramp of the hand contact to 0
    hold_hand: true                  # hand_motion holds the hand where it is

planner:
  tool_frame: left_tool_tip_link     # z = contact normal (up when pushing down)
  hand_task: hand_motion
  posture_task: posture
  contact: hand
  force_task: hand_force
  target_body: block                 # the tool goes to the centre of its top face (along its normal)
  # Each hand move also moves the posture reference of these joints to the move's inverse
  # kinematics, so that the posture task does not pull the hand off its goal.
  ik_joints: [arm_left_1_joint, arm_left_2_joint, arm_left_3_joint, arm_left_4_joint,
              arm_left_5_joint, arm_left_6_joint, arm_left_7_joint]
  timeline:
    - {at: 0.5, do: activate_task, name: hand_motion}
    - {at: 1.0, do: hand_move, duration: 3.0, above_target: 0.005, orientation: target_normal}
    - {at: 4.5, do: hand_move, duration: 2.0, above_target: -0.005, orientation: keep}
    - {at: 7.0, do: add_contact, name: hand}
    - {at: 7.0, do: deactivate_task, name: hand_motion}
    - {at: 7.0, do: activate_force_task, name: hand_force}
    - {at: 7.5, do: force_ramp, duration: 3.0, to: 10.0}    # N, 0 -> 10 N
    - {at: 15.0, do: force_ramp, duration: 5.0, to: 30.0}   # N, 10 -> 30 N, held to the end

monitor:
  tolerance: 1.0e-6                  # W, slack of Hdot <= -v^T N^T tau
  fall_height: 0.8                   # m, base height below which the run counts as a fall
  force_settle: 2.0                  # s skipped at the start of each force plateau (RMS)
