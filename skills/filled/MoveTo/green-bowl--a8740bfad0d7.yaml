apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: green bowl
  target: brown box
  mode: above
  kappa: null
  context:
    meta: Place
    index: 0
    downstream:
    - Release(held)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the green bowl's opening
    normal:
      constraint: none
  template:
    stages:
      lift_clear:
        offset: medium
        tolerance: moderate
      transit:
        offset: far
        tolerance: loose
      settle:
        offset: close
        tolerance: moderate
      fold_over:
        offset: far
        tolerance: loose
      fold_down:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:8ef4902449a7457bd55f9796e6f50cf0a93212ebf04a5a0b4b350638f90aad2a
  cache_key: sha256:0fae38a1940a440e3f35334e3a547c22c04eaa90a08b640530977685e6317518
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''green bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
