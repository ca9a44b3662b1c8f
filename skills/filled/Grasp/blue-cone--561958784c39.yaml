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
  ablation: none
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
  prompt_hash: sha256:eabef8257dc50b1d7314da3b96f2048c53b73327edff170af394d61fcdf95fd2
  cache_key: sha256:bc66a0d073981cba2d2349e9e04da62bf23dfdedf29a2723adf77d45663e0162
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue cone'': family cone (name)'
  - size medium; contract normal upright
  warnings: []
