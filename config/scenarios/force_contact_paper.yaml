# The force-contact scenario with the paper's timing of the contact-loss response (Sec. VI-A):
# force_contact.yaml, but the loss is acted on about 2 s after the block's removal, as in the
# paper (removed at 32.3 s, the force task removed at 34.4 s: "the hand slowly comes down", "the
# system has the time to detect the loss of the contact and remove the task"). Only the two
# detector keys differ (controller.contact_loss):
#   debounce: 2.0           the measured force must stay low for 2 s before the loss is declared
#                           (force_contact.yaml: 50 ms), the paper's delay;
#   max_normal_travel: 0    the tool's travel through the surface is not used (force_contact.yaml:
#                           3 cm), since it fires within 0.1 s of the removal.
# Meanwhile the force task keeps pushing into nothing: what the tank and the passivity
# constraint are for. Paths are relative to this file; keys: README.md beside it.
name: force_contact_paper
duration: 45.0                 # s

robot: ../robots/talos/talos.yaml

sim:
  config: ../sim/talos_plant.yaml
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
  tank: {e_init: 3.0, e_max: 5.0, e_min: 0.1, p_low: -1.0}   # Sec. VI
  tasks:                             # merged by name into the controller file's tasks
    - {name: hand_motion, weight: 100.0}   # as the feet tracking (Table I): beats the posture
  contact_loss:                      # components/wbc/README.md, "Contact-loss detection"
    min_desired_force: 5.0           # N, armed only while the desired normal force is above
    force_fraction: 0.3              # lost when measured < max(floor, fraction * desired) ...
    force_floor: 2.0                 # N
    debounce: 2.0                    # s ... for this long (the paper's ~2 s, header)
    max_normal_travel: 0.0           # m, travel through the surface not used (header)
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
