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
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:f2c8b41fb1f61214ff0f154a282bc7cc010884ca7b0eca59b73fbb4e1982dcbd
  cache_key: sha256:6109fbff57b9a766b712a7bf7901dbc7b89a1ca6f0b49cbb7d843998580fa3c4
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
