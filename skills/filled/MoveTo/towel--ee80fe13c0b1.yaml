apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: towel
  target: towel
  mode: fold
  kappa: null
  context:
    meta: Fold
    index: 2
    downstream: []
    hints:
    - edge
    - to the center
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre line of the towel
    normal:
      constraint: none
  template:
    stages:
      lift_clear:
        offset: close
        tolerance: moderate
      transit:
        offset: far
        tolerance: loose
      settle:
        offset: medium
        tolerance: moderate
      set_down:
        offset: medium
        tolerance: moderate
      fold_over:
        offset: medium
        tolerance: moderate
      fold_down:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:eb4deacd68818d6c0e28c7e608767824d33e9f60436ae58b8737702cc4354678
  cache_key: sha256:17a8bd32521a57ea0f520c5c3a6f020979bbee2486f20f26a44a3f1f8a653217
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''towel'': family cloth (name)'
  - 'rule fold-to-centre: Folding brings the edge over the middle of the object it belongs to.'
  - size large; contract normal none
  warnings: []
