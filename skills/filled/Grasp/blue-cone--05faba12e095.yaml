apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: blue cone
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, @lift)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: the point of the blue cone's wall nearest the robot, a quarter of the way down from its tip
      grasp_right:
        role: held
        description: the point of the wall farthest from the robot, opposite grasp_left, at the same height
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
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:d69bf8feb8e1b68883d17335ff0133dd580ac0c1ce8362da0f85418f03712e67
  cache_key: sha256:baa715bf68854235e903b24cdee964ef745f86027556f225229e0d65cf97e929
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue cone'': family cone (name)'
  - size medium; contract normal upright
  warnings: []
