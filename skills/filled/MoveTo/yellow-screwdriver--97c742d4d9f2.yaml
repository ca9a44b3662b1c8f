apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: yellow screwdriver
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 1
    downstream: []
    hints:
    - handle
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the yellow screwdriver's top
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
  prompt_hash: sha256:4f49db070a79768db88570d8c2153b45927cc7db45f499765f6b4069250f83ba
  cache_key: sha256:582f0a8f86909e40e410fdc0fb7050e90fa11a3b8d757b7622fb2ccce96ed8a9
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow screwdriver'': family elongated (name)'
  - size small; contract normal none
  warnings: []
