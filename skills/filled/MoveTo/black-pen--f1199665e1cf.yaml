apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: black pen
  target: brown box
  mode: above
  kappa: null
  context:
    meta: Place
    index: 0
    downstream:
    - Release(held)
    hints: []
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
  prompt_hash: sha256:67c461745fa101c396af4238be6e2a5f968e476920b4b1dfafad314c74a5d19e
  cache_key: sha256:3dad0498e6e4bdeae0da547b29d447ed0fcb47c9c17cfd59c0f1376822bc9c25
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black pen'': family elongated (name)'
  - size small; contract normal none
  warnings: []
