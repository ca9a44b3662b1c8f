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
  ablation: a2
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
  prompt_hash: sha256:e266e6237f3d2de6e3c958f2fc183c27c32c43201fa41ff445cc11952e27b23c
  cache_key: sha256:bce74dae8a5112171034054afe29456bc98a3efaabd39b4222cff427e6c8e285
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
