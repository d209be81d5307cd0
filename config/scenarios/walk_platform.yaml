# The 20 cm step walk onto a 5 cm platform: walk_20cm with a static box whose top is 5 cm above
# the ground from x = 0.45 m on; the planner takes each foothold's height and normal from an
# OctoMap of the world (planner.terrain) and moves a foothold that would straddle the edge to
# the nearest flat one (planner.walk.edge_clearance, max_adjust). Keys: README.md beside this
# file and components/planner_bridge/README.md ("Walking", "Terrain (OctoMap)").
name: walk_platform
duration: 21.0                 # s

robot: ../robots/talos/talos.yaml

sim:
  config: ../sim/talos_plant.yaml
  bodies:
    - name: platform
      size: [1.0, 1.2, 0.05]     # m; faces on multiples of the terrain resolution
      position: [0.95, 0.0, 0.025]
      quaternion_xyzw: [0.0, 0.0, 0.0, 1.0]
      mass: 0.0                  # static
      friction: 0.8
      restitution: 0.0

controller:
  config: ../controller/talos.yaml   # Tables I/II; the keys below override it
  mode: passive                      # passive | classic
  qp_warm_start: true                # the walk's QPs: warm 57 us, cold 94 us a step (talos.yaml: false)
  tank: {e_init: 3.0, e_max: 5.0, e_min: 0.1, p_low: -1.0}   # Sec. VI

planner:
  posture_task: posture
  terrain:                     # OctoMap of the ground and sim.bodies (planner_bridge README)
    min: [-0.5, -0.7, -0.05]   # m, map extent
    max: [2.0, 0.7, 0.3]
    resolution: 0.01           # m, voxel edge (heights are quantised to it)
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
    step_height: 0.05          # m, swing apex above the higher foothold (0.10 m stepping up)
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
