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
  schema_hash: sha256:8c22f704e4e808cb5518d18abcb9fa1de9217ada3c253503804c92419632c74b
  prompt_hash: sha256:722d132abadad11b22188da50f065d066a8993fbf1f9a9724d4ea17d688e3798
  cache_key: sha256:a8567d687f33e665a4a6ae070f72a642ba48c46efd3b6edb7e784c9dc7c7c468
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
