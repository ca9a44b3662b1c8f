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
  ablation: a2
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
  prompt_hash: sha256:a38dd856f3f5886023b829194a2d079dabb95f64ae8e71cace50f957d057dee0
  cache_key: sha256:26deb53e487624b0a9c958119c541c2a7e8040ddddcf0d47231224cd29fc6183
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
