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
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:5464a083216785e3d9924f6b14eb55cb77ac524796d80d9ea4655f44c9154039
  cache_key: sha256:5fc7e049b93a8df0ba76d4badd23dfebe5a6bd23489b5f3bcd3250132a8221e1
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''bead cup'': family cup (name)'
  - size medium; contract normal upright
  warnings: []
