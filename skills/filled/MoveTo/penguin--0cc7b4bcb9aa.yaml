apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: penguin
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
        description: the centre of the penguin's opening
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
  prompt_hash: sha256:a6da38590241b4ef9872c07f1a3389ad754ebab0418fae21b17bab96d26d7410
  cache_key: sha256:6fa22ce7fb869ef174d95f9e7e405958426c4fb850768e272f3f708ad6e8ba31
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''penguin'': family toy (name)'
  - size medium; contract normal none
  warnings: []
