apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: green bowl
  target: null
  mode: null
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, lift)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the green bowl's rim on the side nearest the robot, inner face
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
  prompt_hash: sha256:3d2739142049a928f0a35f07724c9fba067b401845541d4c02a7b429f06fec04
  cache_key: sha256:33ac2f40027272ae5db12e9dd522edee66ea5279693efbcea508a2e7a4b4edb1
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''green bowl'': family bowl (name)'
  - size medium; contract normal upright
  warnings: []
