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
    - MoveTo(held, fold held)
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
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:3d007ff09f618db04dc013ef026141ae7bb84bc368254519e6fbb009e6290e85
  cache_key: sha256:d8376f9332c8d2c9d16995d200d07f9b5eeb6cb155cdbe2762abd97a4a222156
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''towel'': family cloth (name)'
  - 'rule grasp-to-fold: MoveTo carries the grasped part over the object itself: the grasp must pinch the edge to be folded, not lift the whole object.'
  - size large; contract normal upright
  warnings: []
