apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: red screwdriver
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 1
    downstream: []
    hints:
    - handle
  ablation: none
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the red screwdriver's top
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
      fold_over:
        offset: medium
        tolerance: moderate
      fold_down:
        offset: close
        tolerance: moderate
provenance:
  agent: offline
  model: null
  schema_hash: sha256:d73e78e5f41e1fd71e19e0728b64b9c658040ea983ca7172738f80ded853bf46
  prompt_hash: sha256:0fd44bf7edf58c94eabbe66c34f3b8975e1bc6f5a4f1ee75d1ba98688d8e200e
  cache_key: sha256:ee568cac0aaea3e1fbed3dfcc7ad5c7bdc4cae735aa3fd842a41ac204791e287
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''red screwdriver'': family elongated (name)'
  - size small; contract normal none
  warnings: []
