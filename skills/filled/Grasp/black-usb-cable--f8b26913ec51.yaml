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
  ablation: a2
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
  prompt_hash: sha256:87f8995fe2261cbd248f2ae7bc3a8dc289ae520913c4eed9a1358bbf0dcdf05a
  cache_key: sha256:da172a68e57662c2fb1844730d48d1a358f09ec63ed29a7fae1ac913ee985280
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black usb cable'': family cable (name)'
  - size small; contract normal upright
  warnings: []
