# Project copy of the Galaxea R1-Lite kinematic facts (project data: the URDF and MJCF in this
# folder are generated from this file and robot.yaml by `python -m maniskill.robot.description_builder`).
# Source: the team's shared reference r1lite_kinematics.yaml, itself transcribed from the vendor's
# public URDF (github.com/userguide-galaxea/URDF, R1Lite/urdf_r1lite_2025.urdf). Copied verbatim below;
# edit only to follow a corrected vendor URDF.
#
# Galaxea R1-Lite kinematic facts, transcribed from the vendor's public URDF
# (userguide-galaxea/URDF, file R1Lite/urdf_r1lite_2025.urdf). Units: metres,
# radians, kg; origins are parent-frame xyz + rpy (URDF convention, fixed-axis
# roll-pitch-yaw). Meshes are not included: model links with primitives
# (boxes, capsules, cylinders) sized to these offsets.
robot: r1lite
base_link: base_link
mass_base_kg: 25.114
wheels:   # mobile base, three steered wheels; not used by tabletop skills
  - {steer: steer_motor_joint1, origin_xyz: [0.29183, -0.0014897, 0.18165], wheel: wheel_motor_joint1, wheel_drop_z: -0.11165}
  - {steer: steer_motor_joint2, origin_xyz: [-0.16817, 0.23851, 0.18165], wheel: wheel_motor_joint2, wheel_drop_z: -0.11165}
  - {steer: steer_motor_joint3, origin_xyz: [-0.16817, -0.24149, 0.18165], wheel: wheel_motor_joint3, wheel_drop_z: -0.11165}
torso:
  - {name: torso_joint1, type: revolute, parent: base_link,   child: torso_link1, xyz: [0.091831, 0.00036033, 0.14865], rpy: [0, 0, 0], axis: [0, 1, 0],  lower: -1.5533467075, upper: 0.4188797075, velocity: 2.5, effort: 100, child_mass: 4.807}
  - {name: torso_joint2, type: revolute, parent: torso_link1, child: torso_link2, xyz: [0, -0.00185, 0.35],           rpy: [0, 0, 0], axis: [0, 1, 0],  lower: -2.6878087075, upper: 2.6878087075, velocity: 2.5, effort: 100, child_mass: 2.779}
  - {name: torso_joint3, type: revolute, parent: torso_link2, child: torso_link3, xyz: [9.6485e-05, 0, 0.35],         rpy: [0, 0, 0], axis: [0, -1, 0], lower: -1.5533467075, upper: 1.5533467075, velocity: 2.5, effort: 100, child_mass: 5.433}
head_cameras:   # fixed to torso_link3; stereo pair (RGB)
  - {name: camera_head_left_joint,  xyz: [0.054947, 0.03149, 0.63214],  rpy: [-2.0952, 4.1972e-05, -1.5709]}
  - {name: camera_head_right_joint, xyz: [0.054943, -0.03351, 0.63214], rpy: [-2.0952, 4.1972e-05, -1.5709]}
# Both arms are identical 6-DoF chains; the left base is at +y, the right at -y.
arm_bases:
  left:  {joint: left_arm_base_joint,  parent: torso_link3, xyz: [0, 0.335, 0.12306],  rpy: [0, 0, 0]}
  right: {joint: right_arm_base_joint, parent: torso_link3, xyz: [0, -0.335, 0.12306], rpy: [0, 0, 0]}
arm_chain:   # prefix each name with left_ or right_; parent of joint1 is {side}_arm_base_link
  - {name: arm_joint1, xyz: [0, 0, 0.08605],               rpy: [0, 0, 0], axis: [0, 0, 1], lower: -2.8623467075, upper: 2.8623467075,  velocity: 10.472,  effort: 27, child_mass: 0.839}
  - {name: arm_joint2, xyz: [0, 0.03075, 0.04925],         rpy: [0, 0, 0], axis: [0, 1, 0], lower: 0.0174532925,  upper: 3.1241467075,  velocity: 12.5664, effort: 50, child_mass: 1.09}
  - {name: arm_joint3, xyz: [-0.3, 0.00025004, 0],         rpy: [0, 0, 0], axis: [0, 1, 0], lower: -3.2986467075, upper: -0.0174532925, velocity: 10.472,  effort: 27, child_mass: 0.739}
  - {name: arm_joint4, xyz: [0.1747, 0.00049739, 0.075485], rpy: [0, 0, 0], axis: [0, 1, 0], lower: -1.5533467075, upper: 1.5533467075,  velocity: 32.9867, effort: 14, child_mass: 0.419}
  - {name: arm_joint5, xyz: [0.08, -0.031498, 0.0405],     rpy: [0, 0, 0], axis: [0, 0, 1], lower: -1.5533467075, upper: 1.5533467075,  velocity: 32.9867, effort: 14, child_mass: 0.054}
  - {name: arm_joint6, xyz: [0.022503, 0, -0.0405],        rpy: [0, 0, 0], axis: [1, 0, 0], lower: -2.8623467075, upper: 2.8623467075,  velocity: 32.9867, effort: 14, child_mass: 0.031}
gripper:   # parallel jaw; gripper_link fixed to arm_link6, approach axis is +x of gripper_link
  mount: {joint: gripper_joint, parent: arm_link6, xyz: [0.08165, 0, 0], rpy: [0, 0, 0], mass: 0.604}
  fingers:
    - {name: gripper_finger_joint1, type: prismatic, xyz: [0.03689, 0.013453, 0.00012059],   axis: [0, 1, 0], lower: 0.0,   upper: 0.05, velocity: 0.25, effort: 100, mass: 0.0202}
    - {name: gripper_finger_joint2, type: prismatic, xyz: [0.03689, -0.013453, -0.00012059], axis: [0, 1, 0], lower: -0.05, upper: 0.0,  velocity: 0.25, effort: 100, mass: 0.0202}
wrist_camera:   # Intel RealSense D405 (RGB-D) on each gripper_link
  {joint: D405_joint, parent: gripper_link, xyz: [-0.019206, 0.009, 0.074757], rpy: [-2.268, 0, -1.5708]}
# Sensing used in the paper: two RGB-D views (wrist D405s) and two RGB views (head stereo).
