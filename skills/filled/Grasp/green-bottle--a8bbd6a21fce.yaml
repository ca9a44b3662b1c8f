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
  ablation: a2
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
  prompt_hash: sha256:b7876fb4475d365e53e0554034ca75960f9c25ac5a4ee903f98142e859135068
  cache_key: sha256:4b3ec29e672b81d04e5d782d4a00d228356e0edb088d35e6297f8b13f750157e
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''green bottle'': family bottle (name)'
  - size medium; contract normal horizontal
  warnings: []
