apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: rubber duck
  target: brown box
  mode: above
  kappa: null
  context:
    meta: Place
    index: 0
    downstream:
    - Release(held)
    hints:
    - head
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the rubber duck's opening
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
  prompt_hash: sha256:56d0196ff07a7aeec808db531aee91999532dbb4d1f3ce702a7b26469997d6a7
  cache_key: sha256:d12cbaef6ce8ac726b99d7a5a40ac41c7c782c1cc6cd3a5691490c3c89f5329a
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''rubber duck'': family toy (name)'
  - size medium; contract normal none
  warnings: []
