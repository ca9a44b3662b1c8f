apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: blue water bottle
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, @lift)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: the point of the blue water bottle's body nearest the robot, at a third of its height
      grasp_right:
        role: held
        description: the point of the blue water bottle's body farthest from the robot, opposite grasp_left, at the same height
    normal:
      constraint: horizontal
      tolerance_deg: 20.0
  template:
    stages:
      pre_grasp2:
        offset: medium
        tolerance: moderate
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
  prompt_hash: sha256:651f806203dd8f535534ef2f8aa8beba2fe0097c9b1143ed44d136e698a52676
  cache_key: sha256:a50c278d67be265266f42c624d61c16c13de282e7e1706c88d6fd3aa79dbfc51
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue water bottle'': family bottle (name)'
  - size medium; contract normal horizontal
  warnings: []
