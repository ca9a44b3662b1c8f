apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: red paper cup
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
        description: the point of the red paper cup's rim farthest to the left, seen from the robot
      grasp_right:
        role: held
        description: the point of the red paper cup's rim opposite grasp_left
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
  prompt_hash: sha256:e884370d5d61fa01b93c8e411f697ef86818171d7cb99b9e082e3f517d95c27c
  cache_key: sha256:f226fac68747e18565536f5fe2edfd5217887c20b16cdc9be55b43bc4e7bc3a0
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red paper cup'': family cup (name)'
  - size medium; contract normal upright
  warnings: []
