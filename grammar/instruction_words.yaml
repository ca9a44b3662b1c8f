# The closed word lists of instructions. Verbs are not here: each skill
# declares its own in the library, so a new skill needs no planner change.
determiners: [the, a, an, this, that, these, those, some]
pronouns: [it, them]
possessive_pronouns: [its, their]
# Words that end a clause, besides punctuation (, . ;) and "and" before a verb.
clause_separators: ["then", "after that", "and then", "next", "finally"]
# Words dropped where a clause starts ("first pick the pen, then ...").
clause_openers: ["first", "firstly", "first of all", "to begin", "to start"]
# Prepositions that introduce where the held object goes.
destination_prepositions: ["on top of", "into", "inside", "onto", "in", "on", "to", "over", "above"]
# Destinations that are places on the object itself, not other objects: they
# become hints of the call ("fold the towel's edge to the center").
locations: [center, centre, middle, left, right, front, back, top, side]
# Words dropped wherever they appear.
fillers: [please, carefully, gently, now, up, again]
# A skill without a target role that is given a destination ("pick X into Y")
# continues with the skill that declares this verb, called with (held, target).
destination_verb: place
# A call that needs its object held, of an object no arm holds ("put the pen in the
# box" with the pen on the table), is preceded by the skill of this verb on it.
take_verb: pick
# A held object grasped again in another way (the grasp it holds does not meet
# what the later steps need) is first set down by the skill of this verb.
put_down_verb: put down
# Words that make a name stand for several objects ("both cones", "all the legos",
# "every bowl"): the scene says which; the number is how many there must be (null: any).
quantifiers: {both: 2, all: null, every: null, each: null}
