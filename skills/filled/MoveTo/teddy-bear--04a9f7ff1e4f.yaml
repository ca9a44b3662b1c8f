apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: teddy bear
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 1
    downstream: []
    hints:
    - head
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the teddy bear's top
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
  prompt_hash: sha256:8a5d4314cee3a14c568792165136026e12d221d7a22de557c47cbdc5403bd108
  cache_key: sha256:57cb317610aa6533c99a754818c4d39ddc14c3f288f7c1f1b98ae89cbbd9ac61
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''teddy bear'': family toy (name)'
  - size medium; contract normal none
  warnings: []
