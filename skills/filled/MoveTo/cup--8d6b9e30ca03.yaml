apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: cup
  target: box
  mode: above
  kappa: null
  context:
    meta: Pour
    index: 1
    downstream:
    - Rotate(held, @tilt target)
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the box's opening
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
        offset: medium
        tolerance: moderate
      set_down:
        offset: close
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
  prompt_hash: sha256:1b839959bc580b814ba37bba0fdb27058c86e06143fb1bc0bd2de62659b12ff6
  cache_key: sha256:a8fa68b6b6a4b4d97fa08ad8f7969555e6f2d28e1711105a2800f725db09cea9
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''cup'': family cup (name)'
  - size medium; contract normal none
  warnings: []
