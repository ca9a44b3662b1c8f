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
  ablation: none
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
  prompt_hash: sha256:430d78f94835575dce564dab0c80562bdb863ab4437f20f1c921d50e30beeb3d
  cache_key: sha256:9670690b51af72a7d83a70b6c8b8893bc6039e1923427aa1a459aa2dbe758c99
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
