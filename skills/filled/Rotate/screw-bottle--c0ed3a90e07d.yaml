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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:9b8ebcf7cc1e6db2110689d37aed09497587946749b00a6258f314d556b5a8d3
  cache_key: sha256:6891ff09d39214d176aa50ef08ebe2836bfec3dacbfb5845f6b751fd694d3fea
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
