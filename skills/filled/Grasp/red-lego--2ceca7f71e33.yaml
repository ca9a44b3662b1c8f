apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: red lego
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 0
    downstream:
    - MoveTo(held, @lift)
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      grasp_left:
        role: held
        description: the centre of one of the red lego's long side faces, across its long axis
      grasp_right:
        role: held
        description: the centre of the opposite long side face, opposite grasp_left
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
  prompt_hash: sha256:1653433accafaa39bdf1fe6c502aed66681398a810663d106132c75fb8cda324
  cache_key: sha256:eebd3c0809d1388903d13578621f1f2b2d46d6e332c84e17f9aedb162e56c615
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red lego'': family block (name)'
  - size small; contract normal upright
  warnings: []
