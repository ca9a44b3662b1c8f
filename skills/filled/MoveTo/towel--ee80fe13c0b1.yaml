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
  prompt_hash: sha256:639724661852ea17ee35c2a90aee1bdaffe954fa00007a8b2cfdbf3dc3cb569d
  cache_key: sha256:d1e5a64af84318ace75a6674232216a9d06e97296e1e5d79e35a88184658e2c3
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
