apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: blue towel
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
        description: a point on the top face of the blue towel one finger-width in from its edge nearest the robot
      grasp_right:
        role: held
        description: the point under grasp_left on the same fold of cloth, at the edge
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
        offset: far
        tolerance: loose
      retract:
        offset: far
        tolerance: loose
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:7d73cfed5a2028289b94682f1f1c0be95db8987baab7fa7600102772350043f3
  cache_key: sha256:57c4fac91bccf24bdd265b311685ef570f9615b52145517da2d0d098e19a6e8c
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue towel'': family cloth (name)'
  - size large; contract normal upright
  warnings: []
