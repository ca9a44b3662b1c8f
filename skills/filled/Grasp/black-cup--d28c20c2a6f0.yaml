apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: black cup
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, @lift)
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: the point of the black cup's rim farthest to the left, seen from the robot
      grasp_right:
        role: held
        description: the point of the black cup's rim opposite grasp_left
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
  prompt_hash: sha256:ce88feb15cb6d59f4d7b3f34341e48519b5054e4d4573d91f47348099503f5ad
  cache_key: sha256:3b2ddc58a4e72d6cbc7d836b5d76c86a12c55cf7b6e22f0e4f13864398415ed8
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black cup'': family cup (name)'
  - size medium; contract normal upright
  warnings: []
