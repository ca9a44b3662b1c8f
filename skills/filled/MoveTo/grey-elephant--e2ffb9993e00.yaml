apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: grey elephant
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 1
    downstream: []
    hints:
    - head
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the grey elephant's top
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
  prompt_hash: sha256:c9ba451eb1b79b49a4047035dee4b5505f6ea59724d49be5b57b2ae4c9f5c45e
  cache_key: sha256:a9b7f5e1f3b7ea11cafee0a1366eded8b23d50dca25040903386c8e67409c2dc
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''grey elephant'': family toy (name)'
  - size medium; contract normal none
  warnings: []
