apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: blue marker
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
        description: the centre of the blue marker's top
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
  prompt_hash: sha256:91a80cfc383073c7ef3bd7a1372920c501d43296cc342358a298a0002c84d078
  cache_key: sha256:fbd90781b6985879921d61fe25c6546596f9c1dc996a45bf3452e039f95ac49f
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue marker'': family elongated (name)'
  - size small; contract normal none
  warnings: []
