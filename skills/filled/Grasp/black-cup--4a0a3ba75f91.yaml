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
  ablation: none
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
  prompt_hash: sha256:ffa6eff3cc2fc72520c445f58bb35967a66e7c98bace5c5a8a2dc991dabde4d2
  cache_key: sha256:73c4f9d8bb3df90bb054f6345e620007dc940d2a205ed9ae17355c7282810a51
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black cup'': family cup (name)'
  - size medium; contract normal upright
  warnings: []
