apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: yellow lego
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
        description: the centre of the yellow lego's top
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
  prompt_hash: sha256:ceddfb25dd57ebec93af5047ba318f1d8cc365724adc2956048c12723be44fe3
  cache_key: sha256:d4a6276d3c9074f06f76fc9426c7aee5bc6855a75991097c8ac3cbce4b88aacd
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''yellow lego'': family block (name)'
  - size small; contract normal none
  warnings: []
