apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: green bottle
  target: null
  mode: null
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, lift)
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: the point of the green bottle's body nearest the robot, at a third of its height
      grasp_right:
        role: held
        description: the point of the green bottle's body farthest from the robot, opposite grasp_left, at the same height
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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:522e1f992a591e3bad35075c951789282da620a3de9518fa429575980ff3f07c
  cache_key: sha256:8d731ef0d6b6b79f444808f3ed7757ce65a818edbc148245fb820db9128416a4
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''green bottle'': family bottle (name)'
  - size medium; contract normal horizontal
  warnings: []
