# The ManiSkillFormer model of the Galaxea R1-Lite: everything about the robot that is not a
# vendor fact (those are in facts.yaml). Read by maniskill/robot/robot_spec.py; together with
# facts.yaml it generates r1lite.urdf and r1lite.xml (`python -m maniskill.robot.description_builder`).
# Units: metres, radians, seconds, kilograms; poses are parent-frame xyz + URDF rpy.
# docs/robot.md explains every section.
robot: r1lite
facts: facts.yaml
urdf: r1lite.urdf
mjcf: r1lite.xml

# Joint groups, in command order (the order of the robot's JointState topics).
groups:
  torso: [torso_joint1, torso_joint2, torso_joint3]
  left_arm: [left_arm_joint1, left_arm_joint2, left_arm_joint3,
             left_arm_joint4, left_arm_joint5, left_arm_joint6]
  right_arm: [right_arm_joint1, right_arm_joint2, right_arm_joint3,
              right_arm_joint4, right_arm_joint5, right_arm_joint6]
  left_gripper: [left_gripper_finger_joint1, left_gripper_finger_joint2]
  right_gripper: [right_gripper_finger_joint1, right_gripper_finger_joint2]

# The table the tabletop skills work on: its top is `table_height` above base_link (z up;
# base_link is on the floor, the wheels touching z = 0); 0.75 m is a common table height. Its
# near edge may be 0.30 m in front of base_link (the base, 0.26 m high, fits under it). With the
# torso at home, each arm reaches the table (2 cm over it, gripper pointing down) from x = 0.30
# to 0.55 m on its own side (0.1 .. 0.4 m out from the middle) and to x = 0.45 m on the middle
# line; the head cameras see the table from x = 0.33 m on. tests/robot/test_home_pose.py checks.
# The home pose holds the tool-centre points `above_table` over the table, `in_front` of
# base_link's origin, `lateral` to either side.
workspace:
  table_height: 0.75
  above_table: 0.15
  in_front: 0.45
  lateral: 0.20
  # The box [m, base_link] every trajectory's tool-centre points must stay in (the compiler's
  # safety validator checks it at every sample): from the table top (z = table_height) up to
  # 0.6 m above it, x from 0.10 to 0.90 m in front of base_link, 0.80 m to either side.
  tcp_box:
    lower: [0.10, -0.80, 0.75]
    upper: [0.90, 0.80, 1.35]

# Home [rad, m]: the torso crouches a little and leans its chest 0.8 rad forward (knee −0.4, hip
# +0.4, waist −0.8), bringing the shoulders over the table's edge and the head cameras to look
# down onto it; each tool-centre point is where `workspace` says, the gripper's approach axis
# pointing straight down (its +z forward, so the wrist D405 sits in front of the wrist and looks
# back down at the fingers), fingers open 0.08 m. Found by least squares on the Pinocchio FK and
# rounded to 1 mrad; the arms are identical chains, not mirror images, hence the small left/right
# differences.
home:
  torso_joint1: -0.400
  torso_joint2: 0.400
  torso_joint3: -0.800
  left_arm_joint1: -0.680
  left_arm_joint2: 1.488
  left_arm_joint3: -1.259
  left_arm_joint4: 0.667
  left_arm_joint5: 0.468
  left_arm_joint6: -0.513
  left_gripper_finger_joint1: 0.040
  left_gripper_finger_joint2: -0.040
  right_arm_joint1: 0.691
  right_arm_joint2: 1.495
  right_arm_joint3: -1.267
  right_arm_joint4: 0.672
  right_arm_joint5: -0.475
  right_arm_joint6: 0.523
  right_gripper_finger_joint1: 0.040
  right_gripper_finger_joint2: -0.040

# Park [rad]: where an idle arm waits while the other one works, pulled back and out to its
# own side (tool-centre point at x = 0.30, y = ±0.36 m, 0.25 m over the table, pointing down),
# clear of the other arm's reach across the body (a side grasp is approached across it). The
# compiler parks the other arm before an arm starts on a new object. Found by IK from home.
park:
  left_arm_joint1: -1.169
  left_arm_joint2: 0.751
  left_arm_joint3: -0.909
  left_arm_joint4: 1.346
  left_arm_joint5: 0.721
  left_arm_joint6: -1.023
  right_arm_joint1: 1.123
  right_arm_joint2: 0.749
  right_arm_joint3: -0.903
  right_arm_joint4: 1.305
  right_arm_joint5: -0.703
  right_arm_joint6: 0.968

# Torso postures [rad] the compiler may choose for a program (maniskill/compile/torso_posture.py;
# docs/robot.md, "Torso postures"). On the real R1-Lite the torso's joint-target topic is off
# by default and the vendor moves it by task-space velocity commands; teams running it keep
# it still while the arms work. So the torso takes one of these before a program's first step
# and holds it: the one in which the arms reach the most of the program's grasps, places and
# presses, then the cheapest. No single posture serves both top-down and side grasps near the
# table: `home` (chest leaned 0.8 rad forward) reaches the most top-down grasps on the table,
# `upright` (knee lowered, chest upright: the posture a public R1-Lite tabletop simulation
# uses) brings level grasps in front of the chest within reach and loses the far top-down ones;
# `lean_2` and `lean_1` lie on the straight line between them, a third and two thirds of the
# way from `home` to `upright` (rounded to 0.01 rad). `tall` straightens knee and hip and
# leans the chest half as far as `home`: the shoulders stand 7 cm higher (1.03 m), for places
# high over the table (a cone stacked on a cone, a bowl carried over the box). Measured with
# the project's IK, top-down tools over x 0.30..0.70, |y| <= 0.35 m at z 1.05: tall reaches
# 55 of 99, lean_2 39, home 14, upright 0; at z 0.80: tall 68, home 71. With the arms' joints
# at home each is free of self-collision (tests/robot/test_robot_spec.py). The first is the
# default posture.
torso_postures:
  home: [-0.400, 0.400, -0.800]
  lean_2: [-0.520, 0.790, -0.270]
  lean_1: [-0.650, 1.180, 0.270]
  upright: [-0.770, 1.570, 0.800]
  tall: [-0.200, 0.200, -0.400]

# Parallel-jaw grippers. The finger pads' inner faces touch when both finger joints are 0, so
#   opening [m] = finger_joint1 − finger_joint2,  finger_joint1 = +opening/2, finger_joint2 = −opening/2,
#   stroke [0..100, 100 = open] = 100 · opening / max opening   (the robot's gripper command).
# The tool-centre point (tcp) is midway between the two pads' centres, as an offset from the
# gripper link (same axes: x the approach direction, y from finger 2 towards finger 1). The
# fingertips frame is where the pads end, on the same axis: the tcp moved on by half a pad
# (geometry.finger_pad), 20 mm. A stage places one of the two (`point:` in the skill DSL).
grippers:
  left:
    group: left_gripper
    link: left_gripper_link
    tcp: {name: left_tcp, xyz: [0.06689, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
    fingertips: {name: left_fingertips, xyz: [0.08689, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
  right:
    group: right_gripper
    link: right_gripper_link
    tcp: {name: right_tcp, xyz: [0.06689, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
    fingertips: {name: right_fingertips, xyz: [0.08689, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
gripper_mapping:
  opening: [0.0, 0.10]   # [m], closed .. fully open (finger joints 0 .. ±0.05 m)
  stroke: [0.0, 100.0]   # robot command at those openings

# Limits at two levels. Hard limits are the URDF's motor limits (from facts.yaml; position,
# velocity, effort). Operating limits are what trajectory timing uses on a tabletop: the motor
# speeds (10-33 rad/s) are far from safe. The speed scale multiplies both velocity and
# acceleration; the position margin is kept from each hard position limit.
operating_limits:
  speed_scale: 1.0
  position_margin: 0.02          # [rad] (revolute) ; prismatic fingers use the full stroke
  groups:                        # velocity [rad/s or m/s], acceleration [rad/s² or m/s²]
    torso: {velocity: 0.5, acceleration: 1.0}
    left_arm: {velocity: 1.5, acceleration: 4.0}
    right_arm: {velocity: 1.5, acceleration: 4.0}
    left_gripper: {velocity: 0.1, acceleration: 1.0}
    right_gripper: {velocity: 0.1, acceleration: 1.0}

# Self-collision pairs to check (links of one list against links of the other). Neighbouring
# links and links that cannot meet are left out.
collision_pairs:
  - a: [left_arm_link2, left_arm_link3, left_arm_link4, left_arm_link5, left_arm_link6,
        left_gripper_link, left_gripper_finger_link1, left_gripper_finger_link2, left_D405_link]
    b: [right_arm_link2, right_arm_link3, right_arm_link4, right_arm_link5, right_arm_link6,
        right_gripper_link, right_gripper_finger_link1, right_gripper_finger_link2,
        right_D405_link]
  - a: [left_arm_link3, left_arm_link4, left_arm_link5, left_arm_link6, left_gripper_link,
        left_gripper_finger_link1, left_gripper_finger_link2, left_D405_link,
        right_arm_link3, right_arm_link4, right_arm_link5, right_arm_link6, right_gripper_link,
        right_gripper_finger_link1, right_gripper_finger_link2, right_D405_link]
    b: [base_link, torso_link1, torso_link2, torso_link3]

# Cameras. `mount` is the link the vendor URDF attaches (its frame already has the optical
# axes: z forward, x right, y down); `optical` is the optical frame's pose in the mount, the
# frame every intrinsic and camera pose in the project refers to. Pixels are square, the
# principal point is the image centre, pixel (0, 0) is the centre of the top-left pixel:
#   fy = fx = (height / 2) / tan(fovy / 2),  cx = (width − 1) / 2,  cy = (height − 1) / 2.
cameras:
  - name: head_left
    kind: rgb
    mount: camera_head_left_link
    optical: {name: camera_head_left_optical_frame, xyz: [0.0, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
    width: 1280
    height: 720
    fovy_deg: 60.0               # horizontal 91.5 deg at 16:9
    housing: [0.01, 0.01, 0.01]  # [m] half sizes of a box just behind the optical centre
  - name: head_right
    kind: rgb
    mount: camera_head_right_link
    optical: {name: camera_head_right_optical_frame, xyz: [0.0, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
    width: 1280
    height: 720
    fovy_deg: 60.0
    housing: [0.01, 0.01, 0.01]
  - name: wrist_left             # Intel RealSense D405, colour with aligned depth
    kind: rgbd
    mount: left_D405_link
    optical: {name: left_D405_optical_frame, xyz: [0.0, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
    width: 640
    height: 360
    fovy_deg: 58.0               # the D405's 58 deg vertical; horizontal 89.2 deg (D405: 87)
    depth_range: [0.07, 0.5]     # [m] the D405's ideal range
    housing: [0.021, 0.021, 0.0115]
  - name: wrist_right
    kind: rgbd
    mount: right_D405_link
    optical: {name: right_D405_optical_frame, xyz: [0.0, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
    width: 640
    height: 360
    fovy_deg: 58.0
    depth_range: [0.07, 0.5]
    housing: [0.021, 0.021, 0.0115]

# Primitive geometry [m]. A link listed under `bones` is a capsule from its origin to its child
# joint's origin, of that radius (arm entries apply to both sides: `arm_link2` means
# left_arm_link2 and right_arm_link2). `boxes` are centre + half sizes in the link frame.
# Masses come from facts.yaml; inertias are those of the primitive with that mass.
geometry:
  bones:
    torso_link1: 0.07
    torso_link2: 0.065
    arm_base_link: 0.045
    arm_link1: 0.04
    arm_link2: 0.035
    arm_link3: 0.032
    arm_link4: 0.03
    arm_link5: 0.028
    arm_link6: 0.022
  boxes:
    base_link:
      - {center: [0.06, 0.0, 0.19], half: [0.30, 0.27, 0.07]}
    torso_link3:
      - {center: [0.0, 0.0, 0.10], half: [0.08, 0.27, 0.10]}
      - {center: [0.0, 0.0, 0.40], half: [0.04, 0.04, 0.20]}
      - {center: [0.0, 0.0, 0.63], half: [0.045, 0.09, 0.05]}
    gripper_link:
      - {center: [-0.005, 0.0, 0.0], half: [0.035, 0.07, 0.022]}
  wheel: {width: 0.05}           # radius: the axle height, so the wheels touch z = 0
  finger_pad: {start: 0.01, end: 0.05, thickness: 0.008, height: 0.02, friction: 1.2}

# Joint control as on the robot (docs/robot.md, "Joint control"). Each arm and torso joint has a
# position servo (`kp`) and a velocity servo (`kv`) fed the trajectory's velocity, so its torque is
#   kp·(q_ref − q) + kv·(q̇_ref − q̇) + gravity compensation,  clamped to the facts' effort;
# `armature` is the motor's reflected rotor inertia, `damping` the joint's viscous friction.
# Arm entries apply to both sides. Arm gains give a natural frequency of about 30 rad/s and a
# damping ratio of about 1.2 at the home pose's joint inertias plus armature; the torso's are
# about 15-20 rad/s (torso_joint1, 100 N·m on about 12.6 kg·m², is tuned to its torque limit).
# Each finger has a position servo whose force is capped at `fingers.force`: the gripper squeezes
# with at most that force (the motor's limit is 100 N); the fingers' damping caps the closing
# speed at force / damping = 0.25 m/s, the motor's speed. Physics steps at `timestep`; setpoints
# go out `rate` times a second (a whole number of steps); the servos act at every physics step.
# Units: kp [N·m/rad, N/m], kv [N·m·s/rad, N·s/m], armature [kg·m², kg], damping as kv,
# force [N], timestep [s], rate [Hz].
control:
  timestep: 0.002
  rate: 250.0
  joints:
    torso_joint1: {kp: 2600.0, kv: 360.0, armature: 1.0, damping: 5.0}
    torso_joint2: {kp: 2200.0, kv: 250.0, armature: 1.0, damping: 5.0}
    torso_joint3: {kp: 1000.0, kv: 110.0, armature: 1.0, damping: 5.0}
    arm_joint1: {kp: 200.0, kv: 15.0, armature: 0.1, damping: 1.0}
    arm_joint2: {kp: 350.0, kv: 28.0, armature: 0.1, damping: 1.0}
    arm_joint3: {kp: 200.0, kv: 15.0, armature: 0.1, damping: 1.0}
    arm_joint4: {kp: 60.0, kv: 4.5, armature: 0.03, damping: 0.3}
    arm_joint5: {kp: 40.0, kv: 3.0, armature: 0.03, damping: 0.3}
    arm_joint6: {kp: 30.0, kv: 2.5, armature: 0.03, damping: 0.3}
  fingers: {kp: 3000.0, kv: 20.0, armature: 0.1, damping: 80.0, force: 20.0}
