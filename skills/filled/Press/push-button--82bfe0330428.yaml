apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Press
  object: push button
  target: null
  mode: tap
  kappa: null
  context:
    meta: null
    index: null
    downstream: []
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      press_point:
        role: target
        description: the centre of the push button's top face
    normal:
      constraint: upright
      tolerance_deg: 15.0
  template:
    stages:
      pre_press:
        offset: close
        tolerance: moderate
      press:
        offset: null
        tolerance: precise
        params:
          depth:
            value: 0.005
            unit: m
      release_press:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:0a45c41e6bf6091e04f54a75474486102f1dd7cffb1edd9148c581f4d8cabec5
  cache_key: sha256:866ea2a5f8d57830952a4c0a59d6a56367bc764ae65215e96cfb05c646b57d4f
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''push button'': family button (name)'
  - size small; contract normal upright
  warnings: []
