apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: black cup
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
        description: the point of the black cup's rim farthest to the left, seen from the robot
      grasp_right:
        role: held
        description: the point of the black cup's rim opposite grasp_left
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
  prompt_hash: sha256:0a299de0cb6aaefd27f67196ab29fe3859f24c4a777fa1e8451b8272995b5627
  cache_key: sha256:afc55da059e03d19d46a95d30560dc53bf0610c9ac3d254d61f4de4769499ae4
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black cup'': family cup (name)'
  - size medium; contract normal upright
  warnings: []
