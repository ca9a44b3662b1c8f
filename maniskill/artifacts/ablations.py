"""The paper's ablations, as fill requests and a FilledSkill's `metadata.ablation` name them.

`none` is the method (joint generation); `a1` changes only perception; `a2` is independent
generation (the agents are not shown the meta-skill context).
"""

#: Every ablation a fill request, and so a FilledSkill, may name.
ABLATIONS = ("none", "a1", "a2")
#: The ablations that are filled into artifacts of their own (a1 reuses none's).
FILLED_ABLATIONS = ("none", "a2")
