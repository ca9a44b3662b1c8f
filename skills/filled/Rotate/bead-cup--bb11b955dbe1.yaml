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
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:2fa998c77c3a52aaf8d11cdcfb457a85d4dda2ca2a47ae4abaaaaddb2110dac5
  cache_key: sha256:2997536c06aaad7c4cd032e95cd311f4d550c38e9a0e0d97c52e9bfd4a3e64dd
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
