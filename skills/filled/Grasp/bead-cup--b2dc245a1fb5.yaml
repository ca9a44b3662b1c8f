apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: bead cup
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pour
    index: 0
    downstream:
    - MoveTo(held, @above target)
    - Rotate(held, @tilt target)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: the point of the bead cup's rim farthest to the left, seen from the robot
      grasp_right:
        role: held
        description: the point of the bead cup's rim opposite grasp_left
    normal:
      constraint: upright
      tolerance_deg: 20.0
  template:
    stages:
      pre_grasp2:
        offset: far
        tolerance: loose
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
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:4b96668d8d1314688b38857078354c7a6f1aaf0c9440d0b2df6a62d171ed3d6d
  cache_key: sha256:36ca7f45ce25e8b1ae447833fe8d8b59ef7fc9a1a07dbbd7879caa0101c0ec6c
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''bead cup'': family cup (name)'
  - size medium; contract normal upright
  warnings: []
