"""A run of contact: the steps one arm does with one object, from the step that takes it
to the one that lets it go.

Arm choice looks over a whole run (the arm that grasps an object keeps it until it lets
go). The compiler and the runtime find runs by this one function, from the skills'
contact modes (never their names).
"""

from collections.abc import Sequence

#: Contact modes that begin or go on with a run (a step of `interaction` or `terminate`
#: contact on its own object is a run of one).
CONTINUING = ("establish", "none", "maintain")


def contact_run(steps: Sequence[tuple[str, str | None]], index: int) -> range:
    """The indices of step `index`'s run among `steps`, each given as (contact mode, object
    name): it and the steps after it on the same object, up to and including the first
    that `terminate`s contact. A step that neither begins nor goes on with contact is a
    run of its own."""
    mode, name = steps[index]
    end = index + 1
    if mode in CONTINUING:
        while end < len(steps) and steps[end][1] == name:
            end += 1
            if steps[end - 1][0] == "terminate":
                break
    return range(index, end)
