apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: blue towel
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
        description: a point on the top face of the blue towel at its edge nearest the robot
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
  prompt_hash: sha256:2a3e05f54d0206a737d4bb5d3f709cc0c2586153e5cee4da976920dbc8595986
  cache_key: sha256:9bd2ce9cd53d1be82bbb8f65e370e2170dc74b516356e5f54cf8d88b051c91fa
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue towel'': family cloth (name)'
  - size large; contract normal upright
  warnings: []
