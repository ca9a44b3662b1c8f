apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: towel
  target: null
  mode: lift
  kappa: null
  context:
    meta: Fold
    index: 1
    downstream:
    - MoveTo(held, @fold held)
    hints:
    - edge
    - to the center
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the towel's edge, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the towel's edge, opposite grasp_left
    normal:
      constraint: upright
      tolerance_deg: 20.0
  template:
    stages:
      pre_grasp2:
        offset: far
        tolerance: loose
      pre_grasp1:
        offset: medium
        tolerance: moderate
      grasp:
        offset: null
        tolerance: precise
      post_grasp:
        offset: close
        tolerance: moderate
      retract:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:8b10889a52fd4f60d44a71b4b271a4bb7e528060927408d3e6e2b099e7d96233
  cache_key: sha256:8ebfef1dfa39d2cb767982326064e92d7c20dbf78e305a19689453b0c742a922
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''towel'': family cloth (name)'
  - size large; contract normal upright
  warnings: []
