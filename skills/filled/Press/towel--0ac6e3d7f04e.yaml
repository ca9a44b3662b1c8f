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
  ablation: a2
spec:
  contract:
    keypoints:
      press_point:
        role: target
        description: the centre of the towel, on the half that stays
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
  prompt_hash: sha256:924f24e2d0f9d081aace61ce4575bb95ed21451cee93765193d2822f5d00165a
  cache_key: sha256:6c897be978d5e9df8f16cdc08aa8981c4507f7f394d7ffb7dfea16b2adb97528
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''towel'': family cloth (name)'
  - size large; contract normal upright
  warnings: []
