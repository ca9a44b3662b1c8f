apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: red rope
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
        description: a point on one side of the red rope at the middle of its length
      grasp_right:
        role: held
        description: the point on the other side of the red rope, opposite grasp_left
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
  prompt_hash: sha256:ab48e42729f41e0b13bf9fbcfcecb17bfe1c2b194794a166e5d9013eddb301e0
  cache_key: sha256:e707a540515134b64edbc7352c537bf590962b6ecdc409af8e771277b1d930e9
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red rope'': family cable (name)'
  - size small; contract normal upright
  warnings: []
