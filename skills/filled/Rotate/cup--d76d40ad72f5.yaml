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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:df6eb138ff66a1ea62c8b73001f2385e1da8e836d956191e9ccd5f7bd0c30e99
  cache_key: sha256:69d8483da470e5d130de5b82e4d5c101901b482133a49fe6a44ffb1a1aac510f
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
