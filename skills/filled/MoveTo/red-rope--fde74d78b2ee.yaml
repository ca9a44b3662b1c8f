apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: red rope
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
        description: the centre of the red rope's top
    normal:
      constraint: none
  template:
    stages:
      lift_clear:
        offset: close
        tolerance: moderate
      transit:
        offset: medium
        tolerance: moderate
      settle:
        offset: close
        tolerance: moderate
      fold_over:
        offset: medium
        tolerance: moderate
      fold_down:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:d73bfdd025c8b03fa7d247a41c116dc5000beeb9484dc4b7972c8f28e41f4054
  cache_key: sha256:624c8d8dbcf3c9c35706cab81445ccc94adf71f9cbefd70da97fdb4cb84a780f
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red rope'': family cable (name)'
  - size small; contract normal none
  warnings: []
