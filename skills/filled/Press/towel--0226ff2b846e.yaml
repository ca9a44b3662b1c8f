apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Press
  object: towel
  target: null
  mode: null
  kappa: null
  context:
    meta: Fold
    index: 0
    downstream:
    - Grasp(held)
    - MoveTo(held, above held)
    hints:
    - edge
    - to the center
  ablation: none
spec:
  contract:
    keypoints:
      press_point:
        role: target
        description: the centre of the towel, on the half that stays flat
    normal:
      constraint: upright
      tolerance_deg: 15.0
  template:
    stages:
      pre_press:
        offset: far
        tolerance: loose
      press:
        offset: null
        tolerance: precise
        params:
          depth:
            value: 0.012
            unit: m
      release_press:
        offset: far
        tolerance: loose
provenance:
  agent: offline
  model: null
  schema_hash: sha256:8c22f704e4e808cb5518d18abcb9fa1de9217ada3c253503804c92419632c74b
  prompt_hash: sha256:dcdb85dbec26b6096a193112362c3b556917df47e1d9ba5acf2c405d2ffe3fe5
  cache_key: sha256:50513513b2f0df6a4914569737d39b8e5e6b9c63cb3dfc1ff2e2501bfdcbdd0b
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''towel'': family cloth (name)'
  - 'rule press-to-pin: A fold follows: pressing the half that stays keeps the cloth from sliding while its edge is lifted over it.'
  - size large; contract normal upright
  warnings: []
