apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: towel
  target: towel
  mode: fold
  kappa: null
  context:
    meta: Fold
    index: 2
    downstream: []
    hints:
    - edge
    - to the center
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre line of the towel, where its edge folds to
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
  prompt_hash: sha256:cd62858bf5a51d9b2cff2327727426ee9dc48261944cf274fd13c633f233ce16
  cache_key: sha256:9a7d3697be56778081be41372879ab7681c4bcf64d8ec827baea680b49e64934
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''towel'': family cloth (name)'
  - 'rule fold-to-centre: Folding brings the edge over the middle of the object it belongs to.'
  - size large; contract normal none
  warnings: []
