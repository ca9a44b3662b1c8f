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
        offset: close
        tolerance: moderate
      transit:
        offset: far
        tolerance: loose
      settle:
        offset: medium
        tolerance: moderate
      set_down:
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
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:11348d828aaf0766d3c927f9222bbef1c6e9d1022ad3538a704b0d91d5b4084b
  cache_key: sha256:1d986261116b4f0835f5403769e05c9ecd8c36b9683542d9c4ba9f399d6842e8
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
