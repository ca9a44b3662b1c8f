apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: blue cone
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
        description: the centre of the blue cone's opening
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
  prompt_hash: sha256:2bc0fc59a0af45a02a98a965689036b52f7342457c1d85a765a22f3625d55db3
  cache_key: sha256:71e2a9d443369ed864e53872caf9d5ee28ca3ffcaf163c5166b121f786631a51
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
