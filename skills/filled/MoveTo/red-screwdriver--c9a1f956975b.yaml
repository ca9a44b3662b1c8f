apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: red screwdriver
  target: brown box
  mode: above
  kappa: null
  context:
    meta: Place
    index: 0
    downstream:
    - Release(held)
    hints:
    - handle
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the red screwdriver's opening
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
  prompt_hash: sha256:09bcc59f4e25bfce2c41cff0b384fb6a303b23a004b8554bc1d0e9fc759fcc9c
  cache_key: sha256:2e0d10f553515af53674642a352d5eb59d83377d212e7171be3dee034509a57d
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red screwdriver'': family elongated (name)'
  - size small; contract normal none
  warnings: []
