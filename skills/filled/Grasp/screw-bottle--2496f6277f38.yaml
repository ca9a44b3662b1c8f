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
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:b5707abe64c0bb554fd1721332b8b2fb84081480957a0df1c863f7bc29c6caa9
  cache_key: sha256:58c569c500d6eb471d3110e7d11f112c46ff4952a699e1043dab44c21f1c2176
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
