apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: wrench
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
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: a point on the left side of the wrench's handle, seen from the robot
      grasp_right:
        role: held
        description: the point on the right side of the wrench's handle, opposite grasp_left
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
  prompt_hash: sha256:eae3c33c6acaa88569bf54d74e39aadfb08e973765666eaf5088b64d8f2b72ca
  cache_key: sha256:20d4c98c1da9e569f9fb7b10e6afcf827355c4ab738cfc4d4b710d04bc48ae48
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''wrench'': family elongated (name)'
  - size small; contract normal upright
  warnings: []
