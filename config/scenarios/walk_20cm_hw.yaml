# walk_20cm on the plant with a real robot's imperfections (config/sim/talos_plant_hw.yaml: a
# 1-step command delay, a 3 ms torque lag, 1 N.m Coulomb + 0.5 N.m.s/rad viscous joint
# friction, 19-bit encoders with differentiated velocities, IMU and F/T noise), the controller
# on its base estimator (components/estimation). The one change to walk_20cm besides the plant:
# the tank is also given what the joints' friction takes. The motors lose about 40 J to it over
# the walk, energy that leaves the controller's port for good (nothing refills the tank for it),
# which walk_20cm's per-step design (39 J, cycled step by step) does not budget: with it the tank
# runs dry at 15.5 s and TALOS falls. tank_design.joint_friction gives the design the joints'
# identified friction (here the profile's own figures), and the design adds the friction work
# along the posture's planned joint paths. Keys: README.md beside this file.
name: walk_20cm_hw
duration: 21.0                 # s

robot: ../robots/talos/talos.yaml

sim:
  config: ../sim/talos_plant_hw.yaml
  bodies: []

controller:
  config: ../controller/talos.yaml   # Tables I/II; the keys below override it
  mode: passive                      # passive | classic
  qp_warm_start: true                # the walk's QPs: warm 57 us, cold 94 us a step (talos.yaml: false)
  tank: {e_init: 3.0, e_max: 5.0, e_min: 0.1, p_low: -1.0}   # Sec. VI

planner:
  posture_task: posture
  walk:
    distance: 1.0              # m, each foot's forward travel (the goal)
    step_length: 0.2           # m
    first_step: 0.1            # m
    last_step: 0.1             # m
    first_foot: right
    start_time: 0.5            # s standing before the CoM moves
    first_shift: 1.5           # s, the quasi-static CoM shift onto the left foot
    single_support: 1.2        # s
    double_support: 0.2        # s
    final_shift: 1.0           # s, the CoM back between the feet
    release_duration: 0.2      # s, contact force ramp to 0 before each lift-off
    step_height: 0.05          # m, swing apex above the higher foothold
    touchdown_depth: 0.0       # m
    edge_clearance: 0.05       # m, footholds keep this far (along x) from a step edge
    max_adjust: 0.15           # m, how far a foothold may move to find flat support
    com_segment: 0.1           # s, CoM quintic pieces
    preview: {dt: 0.005, horizon: 1.6, q_zmp: 1.0, r_jerk: 1.0e-6}
    contacts: {left: left_foot, right: right_foot}
    foot_tasks: {left: left_foot_motion, right: right_foot_motion}
    com_task: com
    posture: plan              # plan: the posture follows the walk (IK) | initial: q0 held (the paper)
    # The tank from the reference trajectories (components/planner_bridge/README.md, "The
    # tank of the walk"), with the friction along the planned joint paths (see the top).
    tank_design:
      enabled: true
      energy_margin: 3.0
      power_margin: 2.0
      joint_friction: {coulomb: 1.0, viscous: 0.5}   # N.m, N.m.s/rad per joint (talos_plant_hw's)
    limits: {max_step_length: 0.45, max_step_height: 0.15, min_step_width: 0.10, max_com_offset: 0.4}

monitor:
  tolerance: 1.0e-6                  # W, slack of Hdot <= -v^T N^T tau
  fall_height: 0.8                   # m
  force_settle: 2.0                  # s (unused: no force plateaus)
