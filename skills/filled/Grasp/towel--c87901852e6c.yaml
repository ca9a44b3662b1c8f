apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: towel
  target: null
  mode: null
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
        description: a point on the top face of the towel one finger-width in from its edge nearest the robot
      grasp_right:
        role: held
        description: the point under grasp_left, pinching the edge from below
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
        offset: far
        tolerance: loose
      retract:
        offset: far
        tolerance: loose
provenance:
  agent: offline
  model: null
  schema_hash: sha256:62ed46a722f51386eb7ef4ccb70a8934e0d3a37718ccb5d539e63e3b71c1c448
  prompt_hash: sha256:46402d54cc97e70c257385bfe5ccac067c19d6ff7764eb0fb8bc898d4bb596b1
  cache_key: sha256:ebf2647589932a8f8e65d716f896a961e57af3b423020b483d0834e4f08c9e93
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
