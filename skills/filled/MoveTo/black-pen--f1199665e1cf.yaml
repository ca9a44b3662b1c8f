apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: black pen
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
        description: the centre of the black pen's opening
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
  prompt_hash: sha256:ddd755c1db64c6eee806af51865b0917d3b9291e2384a6c2c44e3bdb652ed55b
  cache_key: sha256:88d85ec28b72efecb254e774586814a55f3b48b02824fae9b82387b84b429eaa
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black pen'': family elongated (name)'
  - size small; contract normal none
  warnings: []
