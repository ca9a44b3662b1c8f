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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:deeda9010acd68b80c2dae4dead2c1a58dd3902601f3cbef363f32049d92366f
  cache_key: sha256:dfab56ab4fccb31d1142370a2dd6c7fbb7fe9a99a396c0085ecb4e84c23e46de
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
