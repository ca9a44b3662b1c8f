apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Rotate
  object: bead cup
  target: brown box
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
        description: the point of the bead cup's rim nearest the brown box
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
  prompt_hash: sha256:190bfdf462c8b7398423ee4aeab29379791dac5f5212083757b56d3350784328
  cache_key: sha256:d3699e5c6af947ac3d63fe7ec50a8d29ee49a5ae1a41f7e854cf9550c25ef59a
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''bead cup'': family cup (name)'
  - 'rule tilt-about-lip: Pouring tips the object about the lip nearest the target, so the contents fall in.'
  - size medium; contract normal none
  warnings: []
