apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Rotate
  object: cup
  target: box
  mode: tilt
  kappa: null
  context:
    meta: Pour
    index: 2
    downstream: []
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      pivot:
        role: held
        description: the point of the cup's rim nearest the box
    normal:
      constraint: none
  template:
    stages:
      tilt:
        offset: null
        tolerance: moderate
      pour_hold:
        offset: null
        tolerance: moderate
      untilt:
        offset: null
        tolerance: moderate
      turn:
        offset: null
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:3487a594d7ca458dbfc61378a6f489c1ef7603d7c4acdcc3be8595e6cb5efe17
  cache_key: sha256:1a5f9dadefcbbb0779746c56c31f5f14d6f09363a0d2c01eb965a549c3905c71
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''cup'': family cup (name)'
  - 'rule tilt-about-lip: Pouring tips the object about the lip nearest the target, so the contents fall in.'
  - size medium; contract normal none
  warnings: []
