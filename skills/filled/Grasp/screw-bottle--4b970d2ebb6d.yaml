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
    - Rotate(held, @turn)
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
  schema_hash: sha256:62ed46a722f51386eb7ef4ccb70a8934e0d3a37718ccb5d539e63e3b71c1c448
  prompt_hash: sha256:cfd504134655e20df1fd6fa16f13a6eb1d9847a69a069980021b003fbd294d36
  cache_key: sha256:8709925d43037d44e25bc52fe911e00bc7873df1fc15e83ded4e1d61b7acc0ff
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''screw bottle'': family bottle (name)'
  - 'need Rotate.axial_grasp (rotate.skill:41) decided grasp_left, grasp_right, normal: Rotate turns the wrist next: only a top-down grasp of the part to turn lets the wrist turn about the part''s own axis without moving the arm.'
  - size medium; contract normal upright
  warnings: []
