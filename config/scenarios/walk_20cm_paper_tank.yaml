# The 20 cm step walk with the paper's own tank (Sec. VI-B, Fig. 6): the tank not designed from
# the references (planner.walk.tank_design.enabled: false) but set as the paper's walk: E_init
# 5 J ("set at its maximum value, 5J, at the beginning of the motion"), E_max 5 J, E_min 0.1 J,
# P_low -1 W, with the threshold following the references (tank.power_limit: reference, the
# paper's Sec. VII and ref. [12]) and a slower gait than walk_20cm.yaml's (2.0 s single and
# 0.6 s double support instead of 1.2 and 0.2 s): walk_20cm.yaml's timing asks the tank for
# 6.7 J at its peak (the CoM's 3.4 J of kinetic energy in the 0.2 s transfers on top of the
# 3.7 J the walk loses), more than the 4.75 J a 5 J tank can give; this gait asks 3.7 J at its
# peak (1.9 J of kinetic energy, 2.1 J lost).
# Paths are relative to this file; keys are in README.md beside it and in
# components/planning/README.md ("Walking").
name: walk_20cm_paper_tank
duration: 34.0                 # s (the walk ends at 31.6 s)

robot: ../robots/talos/talos.yaml

sim:
  config: ../sim/talos_plant.yaml
  bodies: []

controller:
  config: ../controller/talos.yaml   # Tables I/II; the keys below override it
  mode: passive                      # passive | classic
  qp_warm_start: true                # the walk's QPs: warm 57 us, cold 94 us a step (talos.yaml: false)
  # Sec. VI-B; power_limit reference: gamma limits B_sigma to P_low + the references' own draw
  # (components/wbc/README.md, "Valves"); constant (the paper's eq. 28) falls at 5.2 s here
  tank: {e_init: 5.0, e_max: 5.0, e_min: 0.1, p_low: -1.0, power_limit: reference}
  pacing: {enabled: false, time_constant: 0.05}   # true: the plan waits for the tank (README.md)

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
    single_support: 2.0        # s (walk_20cm.yaml: 1.2)
    double_support: 0.6        # s (walk_20cm.yaml: 0.2): slower CoM transfers
    final_shift: 1.0           # s, the CoM back between the feet
    release_duration: 0.2      # s, contact force ramp to 0 before each lift-off
    step_height: 0.05          # m, swing apex above the higher foothold
    touchdown_depth: 0.0       # m
    edge_clearance: 0.05       # m, footholds keep this far (along x) from a step edge
    max_adjust: 0.15           # m, how far a foothold may move to find flat support
    com_segment: 0.2           # s, CoM quintic pieces (0.1 s would pass the timeline's 512 segments)
    preview: {dt: 0.005, horizon: 1.6, q_zmp: 1.0, r_jerk: 1.0e-6}
    contacts: {left: left_foot, right: right_foot}
    foot_tasks: {left: left_foot_motion, right: right_foot_motion}
    com_task: com
    posture: plan              # plan: the posture follows the walk (IK) | initial: q0 held (the paper)
    tank_design: {enabled: false}   # the paper's tank above, not one designed from the plan
    limits: {max_step_length: 0.45, max_step_height: 0.15, min_step_width: 0.10, max_com_offset: 0.4}

monitor:
  tolerance: 1.0e-6                  # W, slack of Hdot <= -v^T N^T tau
  fall_height: 0.8                   # m
  force_settle: 2.0                  # s (unused: no force plateaus)
