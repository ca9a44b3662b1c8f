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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:1840d18e3e4a9be4d5fb7a357fc9ae7bc41b82187089615e88bed6182fffad25
  cache_key: sha256:f7df1b235d1b8e794cb69831f125f23a5b97d93ac64b574154a3cf050888dcdb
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
