apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: orange cone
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
        description: the point of the orange cone's wall nearest the robot, a third of the way down from its tip
      grasp_right:
        role: held
        description: the point of the wall farthest from the robot, opposite grasp_left, at the same height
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
  prompt_hash: sha256:c6622daab5ce1d205bce2c3b0a6ac7118adeb91d3cc64e369c0fc67be17ad6c4
  cache_key: sha256:90ed37d323abaf3cde50ce674dcd279aadfb5b60074db93ea5e6964bf74c04c1
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''orange cone'': family cone (name)'
  - size medium; contract normal horizontal
  warnings: []
