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
  ablation: none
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
  prompt_hash: sha256:786f3d5aceee01d4e7c2b1d3c4f27a336e65f1a9267e85824ab8859c998e27ca
  cache_key: sha256:a1aac0c14ad3c64855f901f1efc801e1f16be0b6981ead8597de87e36acdb7a3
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
