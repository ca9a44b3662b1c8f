apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: grey elephant
  target: null
  mode: null
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, lift)
    hints:
    - head
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the grey elephant's head, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the grey elephant's head, opposite grasp_left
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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:627f1436037fe50b7415c4956eac3c4c830e7838baf7b7161a85c519ff778100
  cache_key: sha256:0daa2f7955d5d6e8568dd016bc1d28f5d2cb0faf036512f92deef98a208c085b
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''grey elephant'': family toy (name)'
  - size medium; contract normal upright
  warnings: []
