apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: cup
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
        description: the point of the cup's rim farthest to the left, seen from the robot
      grasp_right:
        role: held
        description: the point of the cup's rim opposite grasp_left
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
  prompt_hash: sha256:76cbb4c67e78a0af1672f2309efd206757df399dd6cdc5ceb4142a7490df6a02
  cache_key: sha256:7d117d6969f0dbe3bedb8881c94a3899746d5f03f5502aa8a8e085eb780390cd
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''cup'': family cup (name)'
  - size medium; contract normal upright
  warnings: []
