apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: towel
  target: null
  mode: lift
  kappa: null
  context:
    meta: Fold
    index: 1
    downstream:
    - MoveTo(held, @fold held)
    hints:
    - edge
    - to the center
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the top face of the towel at its edge nearest the robot
      grasp_right:
        role: held
        description: the point of the top face two finger-widths farther in than grasp_left
    normal:
      constraint: upright
      tolerance_deg: 20.0
  template:
    stages:
      pre_grasp2:
        offset: far
        tolerance: loose
      pre_grasp1:
        offset: medium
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
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:405f292e5ce043c488f9ace3920571d836a5ff94d9466bb7ff8b9a18a15097a8
  cache_key: sha256:1398955a834ff93da467a8a1f5b19c7e28d36cc095e900d0a78c7a598eb9af90
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''towel'': family cloth (name)'
  - 'need MoveTo.edge_pinch (moveto.skill:49) decided grasp_left, grasp_right, normal: MoveTo carries the grasped part over the object itself: the grasp must pinch the edge to be folded, not lift the whole object.'
  - size large; contract normal upright
  warnings: []
