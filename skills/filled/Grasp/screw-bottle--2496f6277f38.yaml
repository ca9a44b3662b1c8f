apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: screw bottle
  target: null
  mode: stay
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
  schema_hash: sha256:f3218493d1300bb84e24f7318ec2b2ba16c88ed480f6c846aaea85ed3097402e
  prompt_hash: sha256:64d6bf9c764016c9ec0e5ae3d225d7c94029031bea8a668fc24b4a69f6b81126
  cache_key: sha256:c86023eb3d80208e26b8eb8eaac1e7f019eb59f105108e2c862093c726a9a6b0
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''screw bottle'': family bottle (name)'
  - 'need Rotate.axial_grasp (rotate.skill:45) decided grasp_left, grasp_right, normal: Rotate turns the wrist next: only a top-down grasp of the part to turn lets the wrist turn about the part''s own axis without moving the arm.'
  - size medium; contract normal upright
  warnings: []
