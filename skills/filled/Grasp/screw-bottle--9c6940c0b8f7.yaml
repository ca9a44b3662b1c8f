apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: screw bottle
  target: null
  mode: null
  kappa: null
  context:
    meta: Unscrew
    index: 0
    downstream:
    - Rotate(held, turn)
    hints:
    - cap
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the screw bottle's cap, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the screw bottle's cap, opposite grasp_left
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
  prompt_hash: sha256:9ac64f08b57887b8b549f206cc6c9ba3a31fdbce5fc49c9ca8ade40f61ca0323
  cache_key: sha256:ac29c9ff2376135d3fcbb40605bea73c32ea58ee473494119c3e65e752b49f2f
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''screw bottle'': family bottle (name)'
  - size medium; contract normal horizontal
  warnings: []
