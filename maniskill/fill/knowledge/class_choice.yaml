# How the offline skill agent chooses offset and tolerance classes for the
# stages an expert left open. Stages are told apart by their primitive and by
# their place among the stages with the same primitive (first, ..., last), so
# these rules hold for any skill.
offsets:
  # Several stand-offs: far first, then closer; a single one is medium.
  approach_along: {first: far, last: close, only: medium}
  move_above_target: {first: far, last: close, only: medium}
  lift: {only: medium}
  lower_to_table: {only: close}
  retract: {only: medium}
# The object's size shifts classes: small objects need less room, large more.
size_shift:
  small: {medium: close, far: medium}
  large: {close: medium, medium: far}
# Seeing the contract: a side grasp (horizontal normals) comes in low beside
# the object, where a long stand-off would sweep through its neighbours.
contract_shift:
  horizontal: {approach_along: {far: medium}}
# Seeing what follows: an object tipped over its target next swings below where it is
# held as it turns (a cup turned about its rim's diameter dips 11 mm), so its carry
# settles higher over the target. Keys are calls as the context rules spell them.
downstream_shift:
  "Rotate:tilt": {move_above_target: {close: medium}}
# A stage's own mode: a fold turns a flap of the cloth over the rest of it, so the hand
# rises about the flap's length (a quarter of the cloth's width: its edge goes to the centre
# line) and lays it down on the cloth; the sizes scaled by the whole cloth would lift it
# 16-25 cm, out of reach, and leave the edge 3-5 cm over where it lands. Applied after
# the size shift.
mode_shift:
  fold: {move_above_target: {far: medium, medium: close}}
# A deformable object hangs from where it is held: its height once held is how far it
# hangs (a towel pinched at its edge, 21 cm), and a lift or a retreat scaled by that would
# take the hand far out of reach. The hand need only clear what it holds, a little.
# Applied after the size shift.
rigidity_shift:
  deformable: {lift: {far: close, medium: close}, retract: {far: close, medium: close}}
# Tolerance follows how far from contact the stage ends.
tolerance_by_offset: {far: loose, medium: moderate, close: moderate}
# Stages with no offset (rotations, holds) that were left open.
tolerance_without_offset: moderate
# Blank primitive parameters, by kind and object size.
params:
  # Press depth [m] past the surface, measured at the fingertips. A small button yields
  # from about 3 mm and stops at about 6 mm: 5 mm is the middle of that band (pressed 4 mm
  # in, the fingertips went 3.9 mm below the cap's top and the cap just 3.0 mm in MuJoCo).
  length: {small: 0.005, medium: 0.008, large: 0.012}
  angle: {small: 90, medium: 110, large: 120}           # [deg]
  # Symbolic parameters an expert left open take these.
  anchor: current
  direction: approach
  axis: tool_approach
  pivot: tool_center
