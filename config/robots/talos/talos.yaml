# passid's TALOS configuration beside talos.urdf (see README.md): joint order, the frames the
# controller uses, contact geometry, the half-sitting configuration and the torque limits.
# Units: SI (m, rad, N, N.m, s). Frame names are link names of talos.urdf.

urdf: talos.urdf            # relative to this file
root_link: base_link        # free-floating base; no world joint in the URDF

# Configuration q in R^39 = [base position (3, world), base quaternion x y z w (4, base to
# world), the 32 joints in `joints` order]; velocity v in R^38 = [base linear velocity (3),
# base angular velocity (3), both expressed in the base frame, then the 32 joint velocities].
nq: 39
nv: 38

# The 32 actuated (revolute) joints in the model's order: depth-first from base_link, the
# children of a link visited in the alphabetical order of their joint names (urdfdom's order).
# q[7 + i] and v[6 + i] belong to joints[i].
joints:
  - leg_left_1_joint
  - leg_left_2_joint
  - leg_left_3_joint
  - leg_left_4_joint
  - leg_left_5_joint
  - leg_left_6_joint
  - leg_right_1_joint
  - leg_right_2_joint
  - leg_right_3_joint
  - leg_right_4_joint
  - leg_right_5_joint
  - leg_right_6_joint
  - torso_1_joint
  - torso_2_joint
  - arm_left_1_joint
  - arm_left_2_joint
  - arm_left_3_joint
  - arm_left_4_joint
  - arm_left_5_joint
  - arm_left_6_joint
  - arm_left_7_joint
  - gripper_left_joint
  - arm_right_1_joint
  - arm_right_2_joint
  - arm_right_3_joint
  - arm_right_4_joint
  - arm_right_5_joint
  - arm_right_6_joint
  - arm_right_7_joint
  - gripper_right_joint
  - head_1_joint
  - head_2_joint

# Frames (links of talos.urdf) the controller uses.
frames:
  base:                base_link                 # floating base, root of the tree
  waist:               base_link                 # waist orientation task
  torso:               torso_2_link              # chest, after torso_1 (yaw) and torso_2 (pitch)
  imu:                 imu_link                  # IMU, on the torso
  head:                head_2_link
  left_sole:           left_sole_link            # foot contact frames, 0.107 m below the ankle; z up
  right_sole:          right_sole_link
  left_wrist_ft:       wrist_left_ft_link        # wrist force/torque sensor frames
  right_wrist_ft:      wrist_right_ft_link
  left_wrist_ft_tool:  wrist_left_ft_tool_link   # sensor flange (tool side of the F/T sensor)
  right_wrist_ft_tool: wrist_right_ft_tool_link
  left_gripper:        gripper_left_base_link
  right_gripper:       gripper_right_base_link
  left_tool:           left_tool_link            # top end of the cylindrical tool held in the left gripper
  left_tool_tip:       left_tool_tip_link        # tool tip: the force-contact task's frame

# Contacts. Foot contacts are planar rectangles in the sole frame (z = 0 plane, normal +z);
# forces are applied at the 4 vertices. Bounds are on the total normal force of a contact.
contacts:
  feet:
    frames: [left_sole_link, right_sole_link]
    # x in [-0.11, 0.10] (heel to toe), y in [-0.069, 0.069]; counter-clockwise seen from above.
    vertices:
      - [0.1, 0.069, 0.0]
      - [-0.11, 0.069, 0.0]
      - [-0.11, -0.069, 0.0]
      - [0.1, -0.069, 0.0]
    normal: [0.0, 0.0, 1.0]          # contact normal in the sole frame
    friction_coefficient: 0.3        # Coulomb mu, conservative for rubber soles on a floor
    min_normal_force: 5.0            # N; > 0 keeps an active contact from lifting off
    max_normal_force: 1500.0         # N; about 1.7 x the robot's weight (90.27 kg x 9.81)
  tool:
    frame: left_tool_tip_link
    # Point contact at the tool tip; the tool axis is -z of the tip frame, so pushing on a
    # surface in front of the tip gives a reaction force along +z of the tip frame.
    normal: [0.0, 0.0, 1.0]          # in the tip frame, when the tool meets a surface head-on
    friction_coefficient: 0.3
    min_normal_force: 0.0            # N; the tool may leave the surface
    max_normal_force: 100.0          # N; the arm's torque limits allow a few tens of N

# Half-sitting, from talos-data's talos.srdf (group_state half_sitting); the grippers are
# not in the SRDF state and sit at 0 (the upper end of their range [-1.047, 0]).
half_sitting:
  base_position: [0.0, 0.0, 1.01927]      # soles on the z = 0 ground
  base_quaternion_xyzw: [0.0, 0.0, 0.0, 1.0]
  joints:
    leg_left_1_joint:     0.0
    leg_left_2_joint:     0.0
    leg_left_3_joint:     -0.411354
    leg_left_4_joint:     0.859395
    leg_left_5_joint:     -0.448041
    leg_left_6_joint:     -0.001708
    leg_right_1_joint:    0.0
    leg_right_2_joint:    0.0
    leg_right_3_joint:    -0.411354
    leg_right_4_joint:    0.859395
    leg_right_5_joint:    -0.448041
    leg_right_6_joint:    -0.001708
    torso_1_joint:        0.0
    torso_2_joint:        0.006761
    arm_left_1_joint:     0.25847
    arm_left_2_joint:     0.173046
    arm_left_3_joint:     -0.0002
    arm_left_4_joint:     -0.525366
    arm_left_5_joint:     0.0
    arm_left_6_joint:     0.0
    arm_left_7_joint:     0.1
    gripper_left_joint:   0.0
    arm_right_1_joint:    -0.25847
    arm_right_2_joint:    -0.173046
    arm_right_3_joint:    0.0002
    arm_right_4_joint:    -0.525366
    arm_right_5_joint:    0.0
    arm_right_6_joint:    0.0
    arm_right_7_joint:    0.1
    gripper_right_joint:  0.0
    head_1_joint:         0.0
    head_2_joint:         0.0

# Joint torque limits (N.m) = the URDF effort limits (talos-data's figures).
torque_limits:
  leg_left_1_joint:     100.0
  leg_left_2_joint:     160.0
  leg_left_3_joint:     160.0
  leg_left_4_joint:     300.0
  leg_left_5_joint:     160.0
  leg_left_6_joint:     100.0
  leg_right_1_joint:    100.0
  leg_right_2_joint:    160.0
  leg_right_3_joint:    160.0
  leg_right_4_joint:    300.0
  leg_right_5_joint:    160.0
  leg_right_6_joint:    100.0
  torso_1_joint:        78.0
  torso_2_joint:        78.0
  arm_left_1_joint:     44.64
  arm_left_2_joint:     22.32
  arm_left_3_joint:     17.86
  arm_left_4_joint:     17.86
  arm_left_5_joint:     3.0
  arm_left_6_joint:     6.6
  arm_left_7_joint:     6.6
  gripper_left_joint:   1.0
  arm_right_1_joint:    44.64
  arm_right_2_joint:    22.32
  arm_right_3_joint:    17.86
  arm_right_4_joint:    17.86
  arm_right_5_joint:    3.0
  arm_right_6_joint:    6.6
  arm_right_7_joint:    6.6
  gripper_right_joint:  1.0
  head_1_joint:         8.0
  head_2_joint:         4.0

# Joint viscous damping (N.m.s/rad) and Coulomb friction (N.m) as given in talos-data's URDF
# <dynamics> tags. NOT in talos.urdf (the rigid-body model has none); for the plant, if wanted.
joint_friction_reference:
  leg_left_1_joint:     {damping: 0.0, friction: 0.0}
  leg_left_2_joint:     {damping: 0.0, friction: 0.0}
  leg_left_3_joint:     {damping: 0.0, friction: 0.0}
  leg_left_4_joint:     {damping: 0.0, friction: 0.0}
  leg_left_5_joint:     {damping: 0.0, friction: 0.0}
  leg_left_6_joint:     {damping: 0.0, friction: 0.0}
  leg_right_1_joint:    {damping: 0.0, friction: 0.0}
  leg_right_2_joint:    {damping: 0.0, friction: 0.0}
  leg_right_3_joint:    {damping: 0.0, friction: 0.0}
  leg_right_4_joint:    {damping: 0.0, friction: 0.0}
  leg_right_5_joint:    {damping: 0.0, friction: 0.0}
  leg_right_6_joint:    {damping: 0.0, friction: 0.0}
  torso_1_joint:        {damping: 1.0, friction: 1.0}
  torso_2_joint:        {damping: 1.0, friction: 1.0}
  arm_left_1_joint:     {damping: 1.0, friction: 1.0}
  arm_left_2_joint:     {damping: 1.0, friction: 1.0}
  arm_left_3_joint:     {damping: 1.0, friction: 1.0}
  arm_left_4_joint:     {damping: 1.0, friction: 1.0}
  arm_left_5_joint:     {damping: 1.0, friction: 1.0}
  arm_left_6_joint:     {damping: 1.0, friction: 1.0}
  arm_left_7_joint:     {damping: 1.0, friction: 1.0}
  gripper_left_joint:   {damping: 1.0, friction: 1.0}
  arm_right_1_joint:    {damping: 1.0, friction: 1.0}
  arm_right_2_joint:    {damping: 1.0, friction: 1.0}
  arm_right_3_joint:    {damping: 1.0, friction: 1.0}
  arm_right_4_joint:    {damping: 1.0, friction: 1.0}
  arm_right_5_joint:    {damping: 1.0, friction: 1.0}
  arm_right_6_joint:    {damping: 1.0, friction: 1.0}
  arm_right_7_joint:    {damping: 1.0, friction: 1.0}
  gripper_right_joint:  {damping: 1.0, friction: 1.0}
  head_1_joint:         {damping: 0.5, friction: 1.0}
  head_2_joint:         {damping: 0.5, friction: 1.0}
