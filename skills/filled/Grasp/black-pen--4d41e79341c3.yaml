apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: black pen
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
        description: a point on one side of the black pen's shaft at its middle, across its long axis
      grasp_right:
        role: held
        description: the point on the other side of the shaft, opposite grasp_left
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
  prompt_hash: sha256:d09ed7314d766df6ce3a847ae02201a255608ef392bbd8f229f2599d15b063cd
  cache_key: sha256:313e4283ea9762da658185986fbcb28059bc99d1a5269eec463dc70e479460e3
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black pen'': family elongated (name)'
  - size small; contract normal upright
  warnings: []
