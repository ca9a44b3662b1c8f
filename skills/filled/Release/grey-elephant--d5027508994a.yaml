apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: grey elephant
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - head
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
  prompt_hash: sha256:f0225edc8d259a190958506e603ee44eb8872c5f1a584f5e3955c329405e7f51
  cache_key: sha256:f6893791cdf5dd6bacd4eb9bbd91f2a4a9b987fb1c8cc3561a97983e32043548
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''grey elephant'': family toy (name)'
  - size medium; contract normal none
  warnings: []
