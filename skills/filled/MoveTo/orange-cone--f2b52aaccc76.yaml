apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: orange cone
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 1
    downstream: []
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the orange cone's top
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
  prompt_hash: sha256:178b55647d64f8fb643a10f9f126a6229461050f8995516762ec595fc47f3d77
  cache_key: sha256:8ca3a1e23cb9034a1036f1f098a95781db8ec6bd54685523bf9cd1eb6f2cc42a
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''orange cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
