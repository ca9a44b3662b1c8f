apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: lego tower
  target: null
  mode: null
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, lift)
    hints:
    - yellow part
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the lego tower's yellow part, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the lego tower's yellow part, opposite grasp_left
    normal:
      constraint: upright
      tolerance_deg: 20.0
  template:
    stages:
      pre_grasp2:
        offset: medium
        tolerance: moderate
      pre_grasp1:
        offset: close
        tolerance: moderate
      grasp:
        offset: null
        tolerance: precise
      post_grasp:
        offset: close
        tolerance: moderate
      retract:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:05aecf2399a6b6931fe6edf6239b086e037d03f0fdee85e228f403c0499a19af
  cache_key: sha256:7cf64837f4dcfdbba0a41206270a253aef827a5271c747f5923286cef88cb1cf
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''lego tower'': family block (name)'
  - size small; contract normal upright
  warnings: []
