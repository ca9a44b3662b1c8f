apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: white bowl
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 1
    downstream: []
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the white bowl's top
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
  prompt_hash: sha256:e2a98ff4d11f5f32a6e60830fd773d5660059abda3af8536de9bec2eee1a1b81
  cache_key: sha256:521f6323a4b0723dbbc6dda65a0d03f5a3858c2f69b1036a750b5672481c396e
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''white bowl'': family bowl (name)'
  - size medium; contract normal none
  warnings: []
