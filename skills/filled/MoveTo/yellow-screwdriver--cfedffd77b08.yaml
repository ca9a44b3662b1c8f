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
  ablation: none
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
  prompt_hash: sha256:1b2e186fb00baf87d2072946f571d8b0b336248942dabe50771ab1666c0559ac
  cache_key: sha256:15878671d1ca37a8aed985f9d37707c201e89883a6648d6a4c9fc5cce8c8abda
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow screwdriver'': family elongated (name)'
  - size small; contract normal none
  warnings: []
