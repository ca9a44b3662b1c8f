apiVersion: maniskill/v1
kind: FilledSkill
metadata:
  skill: MoveTo
  object: black pen
  target: null
  mode: lift
  kappa: null
  context:
    meta: Pick
    index: 1
    downstream: []
    hints: []
  ablation: a2
spec:
  contract:
    keypoints:
      target_point:
        role: target
        description: the centre of the black pen's top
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
  prompt_hash: sha256:f3bc67acc3af08ae0196230ae642f371ac642ca616c390726771352e79a842bb
  cache_key: sha256:d6c203bcf5c68a83331836fce2dd42ba08993772361f1ca6c1b115ccc03a28e7
  tokens:
    contract: 0
    skill: 0
  seed: null
  kappa_source: name
  notes:
  - 'object ''black pen'': family elongated (name)'
  - size small; contract normal none
  warnings: []
