apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: blue water bottle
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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:2051b86093749c3541f63ca3e6c4dd6a37533690f77db64470838e4f249ec49f
  cache_key: sha256:94607baa9a5d2ebd23b59a3d3a0570d15669c3bee7b045816ddaff2c283c4312
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue water bottle'': family bottle (name)'
  - size medium; contract normal horizontal
  warnings: []
