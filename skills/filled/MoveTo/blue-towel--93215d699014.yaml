apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: blue towel
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 1
    downstream: []
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the blue towel's top
    normal:
      constraint: none
  template:
    stages:
      lift_clear:
        offset: far
        tolerance: loose
      transit:
        offset: far
        tolerance: loose
      settle:
        offset: medium
        tolerance: moderate
      fold_over:
        offset: far
        tolerance: loose
      fold_down:
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:a4b1d678d9b96128276d688153cfc4d5aa774e76f4a0f661a6bc60c26a8617eb
  cache_key: sha256:d10728a09b2191f3221eff616539894c2a45be4878a1de1b82b9f929f4dc08cd
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue towel'': family cloth (name)'
  - size large; contract normal none
  warnings: []
