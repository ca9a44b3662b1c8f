apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: yellow cone
  target: null
  mode: lift
  kappa: null
  context:
    meta: Stack
    index: 1
    downstream:
    - MoveTo(held, above target)
    - Release(held)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the yellow cone's top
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
  prompt_hash: sha256:0104d7ca10aee1829e339401f736c7da98c3ba57a4670451435ea8815ac95058
  cache_key: sha256:8d8ee2ee951ca160b271c7674fe6517aabc10897b59d036796a7f57c7132bff2
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
