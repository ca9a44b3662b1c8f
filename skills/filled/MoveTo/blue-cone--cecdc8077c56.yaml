apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: blue cone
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
        description: the centre of the blue cone's top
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
  prompt_hash: sha256:ffb837b19dbac5d03ec4a1a2aff1365781bfda85f784f123ddb810a24aa41a52
  cache_key: sha256:e73e8e43420d1056239f9993c13ef7eade2bd0d27ed92e5972a1a3d20a0aa02f
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
