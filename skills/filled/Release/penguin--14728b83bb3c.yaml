apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: penguin
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints: []
  ablation: none
spec:
  contract:
    keypoints: {}
    normal:
      constraint: none
  template:
    stages:
      open:
        offset: null
        tolerance: moderate
      withdraw:
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:d18694410a6e851da9481f704882e1fb9899cb4c343eccf74244353bdcb5afb6
  cache_key: sha256:92e487cc2ec2811fae731431d9d9a82f6a25c6d30bbec9d4cd49e5bd380c1202
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''penguin'': family toy (name)'
  - size medium; contract normal none
  warnings: []
