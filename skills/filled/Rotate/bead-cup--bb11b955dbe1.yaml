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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:960317813848311fe073ce3056c4d9128fddb066b5510113f09a0be9bb476488
  cache_key: sha256:0e83452e1c50c5f48b5c52a0f1ae7fd533011ec668bc163371525e8df4e25232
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
