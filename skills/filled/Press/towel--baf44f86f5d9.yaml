apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: Press
  object: towel
  target: null
  mode: pin
  kappa: null
  context:
    meta: Fold
    index: 0
    downstream:
    - Grasp(held, @lift)
    - MoveTo(held, @fold held)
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
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:45c5698c898f317f8adb4e2d8f70694510621b3631488ec5e018786f1497e0a3
  prompt_hash: sha256:672f162a3a98cc11301649e90ee3e08a5205a8b5f9d1c226a52fb3e9dfa7e37b
  cache_key: sha256:f40fa0f656e28badea180125e07c3360f5818e79d0366dfd069110296c5e327a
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
