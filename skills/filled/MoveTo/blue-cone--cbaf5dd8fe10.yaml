apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: blue cone
  target: orange cone
  mode: above
  kappa: null
  context:
    meta: Stack
    index: 2
    downstream:
    - Release(held)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the tip of the blue cone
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
  prompt_hash: sha256:8f114a84a85a6191fbc20b1ac15d4b18941a0182c30ce8e4075f79f762cab4eb
  cache_key: sha256:5752fbef7474cc9c3a7ba66cebd4d8fe35e5145ee76587222c7401ebbe14b96c
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
