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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:45f89e1623d311c29d9eacbcd7c5ad28a15616b492dbe18b02c616d23a859141
  cache_key: sha256:54e218efc03aef3f17cc27fc6c056c3c30e60208d934a75754a348ea9f94ed78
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
