apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: orange cone
  target: brown box
  mode: above
  kappa: null
  context:
    meta: Place
    index: 0
    downstream:
    - Release(held)
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the orange cone's opening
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
  prompt_hash: sha256:4240ab6afd9de22a8e9fefb672b5c158715e5d0d9cbece13269b46df97c9fef4
  cache_key: sha256:a46d3ad7883cae07948bb90691ae7d6ecdb6663835ccd403c2adeb4b8392d8fb
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''orange cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
