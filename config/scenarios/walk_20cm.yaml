# The 20 cm step walk of the paper (Sec. VI-B, Fig. 6): TALOS walks 1 m forward with the passive
# controller, right foot first, first and last steps 10 cm, double support 0.2 s, single
# support 1.2 s, the first CoM swing quasi-static. Paths are relative to this file; keys are in
# README.md beside it and in components/planner_bridge/README.md ("Walking").
name: walk_20cm
duration: 21.0                 # s

robot: ../robots/talos/talos.yaml

sim:
  config: ../sim/talos_plant.yaml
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
    # tank of the walk"): off = the paper's 5 J / -1 W above, with which the robot falls.
    tank_design: {enabled: true, energy_margin: 3.0, power_margin: 2.0}
    limits: {max_step_length: 0.45, max_step_height: 0.15, min_step_width: 0.10, max_com_offset: 0.4}

monitor:
  tolerance: 1.0e-6                  # W, slack of Hdot <= -v^T N^T tau
  fall_height: 0.8                   # m
  force_settle: 2.0                  # s (unused: no force plateaus)
