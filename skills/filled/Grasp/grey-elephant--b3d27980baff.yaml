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
  ablation: none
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
  prompt_hash: sha256:0f81cec5a35b34451b14c0070ffe37c37e6a24b6b4c48f4de46010ab10ca9a9f
  cache_key: sha256:e907dafe5c33448ad7a9ef8fd1a56c1fe981f9feca0ec796036fee7824bf1577
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''grey elephant'': family toy (name)'
  - size medium; contract normal upright
  warnings: []
