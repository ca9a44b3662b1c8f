apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: blue bowl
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
        description: a point on the blue bowl's rim on the side nearest the robot, inner face
      grasp_right:
        role: held
        description: the point of the same rim section on the outer face, opposite grasp_left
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
  prompt_hash: sha256:b240a8bba3bcbe5401f6ca576050488a1f108c77fc3a58a527532e334eaa5534
  cache_key: sha256:a9d6b2e76f13072db1f6cc971f6d4cd7b51c1baca9d0bccf88e16bb671e7619e
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue bowl'': family bowl (name)'
  - size medium; contract normal upright
  warnings: []
