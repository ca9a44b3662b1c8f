apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: blue bowl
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
        description: a point on the blue bowl's rim on the side nearest the robot, inner face
      grasp_right:
        role: held
        description: the point of the same rim section on the outer face, opposite grasp_left
    normal:
      constraint: upright
      tolerance_deg: 20.0
  template:
    stages:
      pre_grasp2:
        offset: far
        tolerance: loose
      pre_grasp1:
        offset: close
        tolerance: moderate
      grasp:
        offset: null
        tolerance: precise
      post_grasp:
        offset: medium
        tolerance: moderate
      retract:
        offset: medium
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:5b2ed42ed2c249880cd85e427ce865c965ab0ad86334844be8e00bc577897557
  cache_key: sha256:d18265c61012eb3a6ed24b51c15e39c8b6807e1a78d30a074838c9ccd4be2af6
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue bowl'': family bowl (name)'
  - size medium; contract normal upright
  warnings: []
