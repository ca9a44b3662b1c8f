apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: black usb cable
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
        description: a point on one side of the black usb cable at the middle of its length
      grasp_right:
        role: held
        description: the point on the other side of the black usb cable, opposite grasp_left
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
  prompt_hash: sha256:bc32f8105dddebfc45258cc51085f4677aa4d344f5792a60522312dc5f9884f7
  cache_key: sha256:9c354ad1051e55d7d35bd6fe82bfd241f7d75e7229cb656e02ce6b7e23012e65
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black usb cable'': family cable (name)'
  - size small; contract normal upright
  warnings: []
