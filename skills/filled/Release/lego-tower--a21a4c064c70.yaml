apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Release
  object: lego tower
  target: null
  mode: null
  kappa: null
  context:
    meta: Place
    index: 1
    downstream: []
    hints:
    - yellow part
  ablation: a2
spec:
  contract:
    keypoints: {}
    normal:
      constraint: none
  template:
    stages:
      open:
        offset: null
        tolerance: moderate
      withdraw:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:0504bb886bc684b0f66337fe240b64fc666bf291c8e414446fa5e4c6b4b5a57c
  cache_key: sha256:81c9413b71e1728d1b5848d57ff0602a57539dbcddb4bdc0eee7e416f1612d6a
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''lego tower'': family block (name)'
  - size small; contract normal none
  warnings: []
