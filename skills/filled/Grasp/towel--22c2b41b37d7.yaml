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
        description: a point on the top face of the towel at its edge farthest to the right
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
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:b079577214667c33c6e2aa60a692fdca70611fbe748d19d243836aa3c7c3b6b4
  cache_key: sha256:dfe65c77b8aeedc7eec8d4daf0998e3b1f0eac988bfbad4dcbba2ba381d1dbd8
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''towel'': family cloth (name)'
  - 'need MoveTo.edge_pinch (moveto.skill:51) decided grasp_left, grasp_right, normal: MoveTo carries the grasped part over the object itself: the grasp must pinch the edge to be folded, not lift the whole object.'
  - size large; contract normal upright
  warnings: []
