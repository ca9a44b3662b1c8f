apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: penguin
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
        description: a point on the left of the penguin's body where it is widest
      grasp_right:
        role: held
        description: the point on the right of the body opposite grasp_left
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
  prompt_hash: sha256:340ba7ad9e51e2e411b74c7d70e1bd500dd37bfa2006d1651526d439d1ac5ee0
  cache_key: sha256:b029352bf8bcf979f5e6635e6481f4fa1123fa279a579d94c5a2f90998989a49
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''penguin'': family toy (name)'
  - size medium; contract normal upright
  warnings: []
