apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: lego tower
  target: brown box
  mode: above
  kappa: null
  context:
    meta: Place
    index: 0
    downstream:
    - Release(held)
    hints:
    - yellow part
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the brown box's opening
    normal:
      constraint: none
  template:
    stages:
      lift_clear:
        offset: close
        tolerance: moderate
      transit:
        offset: medium
        tolerance: moderate
      settle:
        offset: close
        tolerance: moderate
      set_down:
        offset: close
        tolerance: moderate
      fold_over:
        offset: close
        tolerance: moderate
      fold_down:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:c7a0433257dbef164cd05f1de72676cd2c2c046fce301b883a17910ad4822371
  prompt_hash: sha256:aabb409d142e778a24d27b3b57a14b628bbc71c0bda7d978d0523c0cbe769cd3
  cache_key: sha256:10461902292629fed25a49905b265d902f0d8065a8aedab24ffe18f84d7c2ac2
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''lego tower'': family block (name)'
  - size small; contract normal none
  warnings: []
