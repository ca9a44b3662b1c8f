apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: allen key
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
        description: the centre of the allen key's top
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
  prompt_hash: sha256:7cce659566bb258db521b3eddc56e0e2959d4b869589edd9c76a7084d5016bc5
  cache_key: sha256:5aa21f7bd7314eb99dcd99f3d0cac5438791713e802bd055097de3c37c47f7cb
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''allen key'': family elongated (name)'
  - size small; contract normal none
  warnings: []
