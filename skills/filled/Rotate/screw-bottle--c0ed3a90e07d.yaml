apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Rotate
  object: screw bottle
  target: null
  mode: turn
  kappa: null
  context:
    meta: Unscrew
    index: 1
    downstream: []
    hints:
    - cap
  ablation: none
spec:
  contract:
    keypoints:
      pivot:
        role: held
        description: the centre of the screw bottle's cap's top
    normal:
      constraint: upright
      tolerance_deg: 20.0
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
  prompt_hash: sha256:67500ba503d0555aef30d93ba0ccf20ff417fa1c1fb9d7c128f21e9ea1864872
  cache_key: sha256:0e4ebb8f03e4b5abdcf87cef34e2be21ecd9c7da2add63bb6fa8485431ef1277
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''screw bottle'': family bottle (name)'
  - 'rule turn-about-axis: Unscrewing turns about the part''s own vertical axis, through the centre of its top.'
  - size medium; contract normal upright
  warnings: []
