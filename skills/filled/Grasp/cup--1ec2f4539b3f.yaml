apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: cup
  target: null
  mode: null
  kappa: null
  context:
    meta: Pour
    index: 0
    downstream:
    - MoveTo(held, above target)
    - Rotate(held, tilt target)
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: the point of the cup's body wall nearest the robot, at mid-height, below the rim
      grasp_right:
        role: held
        description: the point of the cup's body wall farthest from the robot, opposite grasp_left, at the same height
    normal:
      constraint: horizontal
      tolerance_deg: 20.0
  template:
    stages:
      pre_grasp2:
        offset: medium
        tolerance: moderate
      pre_grasp1:
        offset: close
        tolerance: moderate
      grasp:
        offset: null
        tolerance: precise
      post_grasp:
        offset: medium
        tolerance: moderate
      retract:
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:296974eb848a92227e123c3f00c0d034f26fd0b2b4e528017133a16ecb9e4a55
  cache_key: sha256:d6319684a1e3583e7f946c77c27d88a4fe1bd8dbb93a95e4e92f6a27b2b5c346
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''cup'': family cup (name)'
  - 'rule grasp-for-tilt: Rotate tilts the object next: a top-down rim grasp would put the gripper in the way of the tilt and collide, so grasp the body from the side.'
  - size medium; contract normal horizontal
  warnings: []
