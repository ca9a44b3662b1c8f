apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: bead cup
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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:7708841d4dbb59d287f946dcf3d31e4b8a3b30ddd588f70de14b15b16d5c150c
  cache_key: sha256:3601f30f0882542765021ecf3fe4f8bc855be309b5eefc7fd323da5a6a28d4e6
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''bead cup'': family cup (name)'
  - size medium; contract normal upright
  warnings: []
