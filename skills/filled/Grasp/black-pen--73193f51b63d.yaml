apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: black pen
  target: null
  mode: null
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, lift)
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on one side of the black pen's shaft at its middle, across its long axis
      grasp_right:
        role: held
        description: the point on the other side of the shaft, opposite grasp_left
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
  prompt_hash: sha256:74e9e05fc36ed620bb77b62d76192e9736f9631cffb655c7b6d53a0296a9ab62
  cache_key: sha256:68ef139a6fbc3890d038ab7a2fb6e195fbd6133d3dbc28e50f272d3c60e114af
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black pen'': family elongated (name)'
  - size small; contract normal upright
  warnings: []
