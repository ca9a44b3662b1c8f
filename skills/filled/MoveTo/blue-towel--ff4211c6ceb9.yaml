apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: blue towel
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
        description: the centre of the blue towel's opening
    normal:
      constraint: none
  template:
    stages:
      lift_clear:
        offset: far
        tolerance: loose
      transit:
        offset: far
        tolerance: loose
      settle:
        offset: medium
        tolerance: moderate
      fold_over:
        offset: far
        tolerance: loose
      fold_down:
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:26d902ce55e9e887c053a0d9c91b3f767b3410c724050b6fb39b034bb337a64d
  cache_key: sha256:6d531f393350f26d8872246a417f19c962fcabf70e6f16714e6620c8cfbe44a5
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue towel'': family cloth (name)'
  - size large; contract normal none
  warnings: []
