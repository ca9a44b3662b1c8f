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
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:2c50c3bf211095feda608343223d4aab8a5a85a0f4a9213053118289d3be052d
  cache_key: sha256:366f462ed1a6d1ce54ca3ba394546ee141ba2d9a9fd4c89cf24eac90ff65f1e9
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
