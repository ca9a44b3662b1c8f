apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: screw bottle
  target: null
  mode: null
  kappa: null
  context:
    meta: Unscrew
    index: 0
    downstream:
    - Rotate(held, turn)
    hints:
    - cap
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left edge of the screw bottle's cap's top, seen from the robot
      grasp_right:
        role: held
        description: the point on the right edge of the screw bottle's cap's top, opposite grasp_left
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
  prompt_hash: sha256:4ef50f87f6d172bc0688124f32d338c93b93c257fffd83116fbb4a6bde3f7d5a
  cache_key: sha256:9ad34d71c2013c47eb84cea89ea3582d3617debdf6b2414716159bfd9cdb3efa
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''screw bottle'': family bottle (name)'
  - 'rule grasp-for-turn: Rotate turns the wrist next: only a top-down grasp of the part to turn lets the wrist turn about the part''s own axis without moving the arm.'
  - size medium; contract normal upright
  warnings: []
