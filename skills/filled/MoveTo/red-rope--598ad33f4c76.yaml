apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: red rope
  target: brown box
  mode: above
  kappa: null
  context:
    meta: Place
    index: 0
    downstream:
    - Release(held)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the brown box's opening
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
      set_down:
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
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:95a35e4ef4679e392d358a710d192a2b15d807d754e0ed8b6dd378158aa5aee8
  cache_key: sha256:c642fd1abe00a3316e64d5bde6bc93483f6ec13e9aa8b3d1b99cd4f5262633ea
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red rope'': family cable (name)'
  - size small; contract normal none
  warnings: []
