apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Grasp
  object: blue lego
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
        description: the centre of one of the blue lego's long side faces, across its long axis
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
  prompt_hash: sha256:e7a6e9912af98d1e4bb49e20e6467b2b23a558e2ea57db8193aadf0577414b79
  cache_key: sha256:d8d3110e388cef5976362b18dcb8452c73144650770044403edba6eed6d20bc1
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''blue lego'': family block (name)'
  - size small; contract normal upright
  warnings: []
