apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: penguin
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, @lift)
    hints:
    - head
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the penguin's head, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the penguin's head, opposite grasp_left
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
  prompt_hash: sha256:a368dfed482083e068a90cf705ecc39b09d380daa07a22bcf6e3d5ad15eae874
  cache_key: sha256:a73efb767217c91829d67c6762dded2bf4b97b3a2f6d5a881f5de216db9d15f4
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''penguin'': family toy (name)'
  - size medium; contract normal upright
  warnings: []
