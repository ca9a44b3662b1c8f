# The vocabulary the keypoint resolver understands in a contract keypoint's
# description (maniskill/perception/keypoint_description.py). Everything is
# found from the object's points, normals and colours alone: no part labels
# come from the simulator or the camera. Phrases are matched longest first.
#
# Parts: where on the object the point lies. A description may chain them
# ("the cap's top": the top of the cap); the last one named is the surface the
# point lies on, the ones before it the region it lies in.
parts:
  body: [body, shaft, main part]
  side: [side, sides, side face, flank]
  wall: [wall, body wall]
  rim: [rim, lip, rim section]
  opening: [opening, mouth]
  top: [top, top face, upper face]
  bottom: [bottom, bottom face, underside]
  base: [base, foot]
  handle: [handle, grip]
  neck: [neck]
  cap: [cap, lid]
  head: [head]
  tip: [tip, point end, apex]
  edge: [edge, border]
  corner: [corner]
  centre: [centre, center, middle, centre point]
  centre_line: [centre line, center line]
# Relations: which of the part's points, as a ranking or a filter.
relations:
  nearest_robot: [nearest the robot, closest to the robot, nearest to the robot, toward the robot, facing the robot]
  farthest_robot: [farthest from the robot, furthest from the robot, away from the robot]
  nearest_target: [nearest the target, toward the target]
  left: [left, farthest to the left, leftmost, on the left]
  right: [right, farthest to the right, rightmost, on the right]
  mid_height: [mid-height, mid height, half its height, halfway up]
  middle_of_length: [at the middle of its length, middle of its length, middle of its long axis, at its middle]
  upper: [upper, high on, near the top]
  lower: [lower, low on, near the bottom]
  widest: [widest, where it is widest]
  narrowest: [narrowest, where it is narrowest]
  inside: [inner face, inside, inner]
  outside: [outer face, outside, outer]
  across_long_axis: [across its long axis, across the long axis, long side faces, long side face, long sides]
  same_height: [at the same height]
  below_rim: [below the rim]
  # A half: the points on one side of a line through the object's middle, seen
  # from the robot (the half of a towel pinned while its other edge is folded).
  left_half: [left half, half on the left]
  right_half: [right half, half on the right]
  near_half: [half nearest the robot, near half]
  far_half: [half farthest from the robot, far half]
  seen_from_robot: [seen from the robot]
# Height fractions: "at a third of its height" (from the bottom), "a third of
# the way down from its tip" (from the top).
fractions: {a third: 0.3333, a quarter: 0.25, half: 0.5, two thirds: 0.6667, three quarters: 0.75}
fraction_from_bottom: [of its height, up its height, of the way up]
fraction_from_top: [of the way down from its tip, of the way down from its top, of the way down]
# "opposite grasp_left": the point across the object from another keypoint
# (an antipodal grasp); "under grasp_left": below it (a pinch of a thin edge);
# "two finger-widths farther in than grasp_left": beyond it toward the centre,
# on the same surface (a pinch of a cloth lying flat, which has no second layer to reach).
references:
  opposite: [opposite, on the other side of the, the other side of the, other side]
  under: [under, below, beneath]
  same_section: [the same rim section, the same fold of cloth]
  inward: [two finger-widths farther in than]
# Colours of parts ("the yellow part"): matched against the points' RGB.
colours:
  red: [0.8, 0.1, 0.1]
  green: [0.1, 0.6, 0.2]
  blue: [0.1, 0.3, 0.8]
  yellow: [0.9, 0.8, 0.1]
  orange: [0.95, 0.5, 0.1]
  black: [0.08, 0.08, 0.08]
  white: [0.92, 0.92, 0.92]
  grey: [0.5, 0.5, 0.5]
  gray: [0.5, 0.5, 0.5]
  brown: [0.5, 0.3, 0.15]
# Words that carry no meaning for the resolver.
# ("on" is quoted: bare, YAML reads it as true.) "target" stands for the step's target
# object, whose name is taken out of the description first.
fillers: [a, an, the, point, of, "on", at, its, it, is, where, one, to, from, in, and, by,
          same, that, this, seen, robot, part, face, section, pinching, fold, cloth, line,
          way, other, target]
# A keypoint whose description is missing (ablation A1 withholds it) or says
# nothing the resolver understands gets its label's default, with a warning
# in the trace (a fallback, counted by the benchmark).
defaults:
  grasp_left: the point of the top farthest to the left
  grasp_right: the point of the top opposite grasp_left
  target_point: the centre of the top
  press_point: the centre of the top
  pivot: the point of the rim nearest the target
  generic: the centre of the top
