apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: red paper cup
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
        description: the centre of the red paper cup's top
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
  prompt_hash: sha256:ab9c1893da5a2c4a9f42d346c8f64a7c19d38883c6c5e44e09f22267e9ddc298
  cache_key: sha256:30e1ad5ba4402b63666fa5655f897b10ab3c0b7d1bfd3b00b0ade3538d551422
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red paper cup'': family cup (name)'
  - size medium; contract normal none
  warnings: []
