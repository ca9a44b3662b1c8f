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
  ablation: a2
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
  schema_hash: sha256:f3218493d1300bb84e24f7318ec2b2ba16c88ed480f6c846aaea85ed3097402e
  prompt_hash: sha256:459b01e015dbb494627cd5f1ba1a141c753622f66a0cc8cf6290f90912f57555
  cache_key: sha256:d70ddf4b9c099e9d2fc8e96e5b1407e03cd4106e5b1e29d86ddf1e6b2b5def54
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
