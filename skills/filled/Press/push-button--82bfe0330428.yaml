apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Press
  object: push button
  target: null
  mode: tap
  kappa: null
  context:
    meta: null
    index: null
    downstream: []
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      press_point:
        role: target
        description: the centre of the push button's top face
    normal:
      constraint: upright
      tolerance_deg: 15.0
  template:
    stages:
      pre_press:
        offset: close
        tolerance: moderate
      press:
        offset: null
        tolerance: precise
        params:
          depth:
            value: 0.005
            unit: m
      release_press:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:247b26f9e6e80d24b58e11b1b236c74ccd712a8d56d84d8fd4d9552af753f731
  cache_key: sha256:6bb0be0062a671f0199c2c53e5e0f17e8b6218ffa9869e371e569072b03d65ec
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''push button'': family button (name)'
  - size small; contract normal upright
  warnings: []
