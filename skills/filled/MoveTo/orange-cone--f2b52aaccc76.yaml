apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: orange cone
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 1
    downstream: []
    hints: []
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the orange cone's top
    normal:
      constraint: none
  template:
    stages:
      lift_clear:
        offset: medium
        tolerance: moderate
      transit:
        offset: far
        tolerance: loose
      settle:
        offset: close
        tolerance: moderate
      set_down:
        offset: close
        tolerance: moderate
      fold_over:
        offset: far
        tolerance: loose
      fold_down:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:ab4412921721248d3ced1410ccf49e1b94436bbee47d198c332342b093ba0e75
  cache_key: sha256:9114f06a92e6cf19147dd6290968d239eb46fdf940970129163da9ea2c0af2ed
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''orange cone'': family cone (name)'
  - size medium; contract normal none
  warnings: []
