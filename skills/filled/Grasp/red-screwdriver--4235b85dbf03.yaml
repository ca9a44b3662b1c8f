apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: red screwdriver
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, @lift)
    hints:
    - handle
  ablation: none
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the red screwdriver's handle, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the red screwdriver's handle, opposite grasp_left
    normal:
      constraint: upright
      tolerance_deg: 20.0
  template:
    stages:
      pre_grasp2:
        offset: medium
        tolerance: moderate
      pre_grasp1:
        offset: close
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
  prompt_hash: sha256:450a1b86cd6cfbdfb60c6cf35f1e4fa3b018353460fa6c471811a84188cd8b32
  cache_key: sha256:a8c2cb3b3aecbfbce4a50b4781628788b9e80adbfaad86f2727bb2f092ba6077
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red screwdriver'': family elongated (name)'
  - size small; contract normal upright
  warnings: []
