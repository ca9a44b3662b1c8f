"""The success predicates by name, so a scene file names its tasks' goals in data.

```yaml
success:                               # in a scene file (examples/scenes/*.yaml)
  - task: unscrew the cap of the screw bottle       # one of the scene's `tasks`
    predicate: cap_turned
    object: screw_bottle
  - task: stack the blue cone on the orange cone, then ...
    predicate: sequence
    steps:
      - {predicate: cone_stacked, object: blue_cone, target: orange_cone}
```

Each predicate's parameters name scene objects (their ids); reading checks they exist and are
of the right kind (a container for `target` of `in_target`, a screw-cap fixture for
`cap_turned`, ...), so a wrong name fails when the scene is loaded, not at the end of a run.
"""

from collections.abc import Callable, Mapping
from dataclasses import dataclass

from maniskill.sim.objects.fixture_spec import BeadsSpec, PushButtonSpec, ScrewCapSpec
from maniskill.sim.objects.object_spec import ObjectSpec
from maniskill.sim.scene_yaml import SceneYaml
from maniskill.sim.success.beads_in_target_predicate import BeadsInTarget
from maniskill.sim.success.button_pressed_predicate import ButtonPressed
from maniskill.sim.success.cap_turned_predicate import CapTurned
from maniskill.sim.success.cone_stacked_predicate import ConeStacked
from maniskill.sim.success.container_hollow import hollow_of
from maniskill.sim.success.edge_folded_predicate import EDGES, EdgeFolded
from maniskill.sim.success.in_target_predicate import InTarget
from maniskill.sim.success.sequence_predicate import Sequence
from maniskill.sim.success.success_errors import UnknownPredicateError
from maniskill.sim.success.success_predicate import SuccessPredicate
from maniskill.yaml_fields import choices

#: Scene objects by id → their library records.
SceneObjects = Mapping[str, ObjectSpec]
Builder = Callable[[SceneYaml, SceneObjects], SuccessPredicate]


@dataclass(frozen=True)
class PredicateKind:
    """A registry entry: its `name`, its parameters (`fields`), what it checks (`summary`)
    and how to `build` it from a YAML node."""

    name: str
    fields: tuple[str, ...]
    summary: str
    build: Builder


def _object(node: SceneYaml, objects: SceneObjects, test: Callable[[ObjectSpec], bool],
            kind: str) -> str:
    """The scene id in `node`, which must name an object passing `test` (a `kind`)."""
    ident = node.choice(objects)
    if not test(objects[ident]):
        fitting = [i for i, spec in objects.items() if test(spec)]
        raise node.fail(f"'{ident}' is not {kind}; {kind} here: {choices(fitting) or 'none'}")
    return ident


def _container(spec: ObjectSpec) -> bool:
    return hollow_of(spec) is not None


def _anything(spec: ObjectSpec) -> bool:
    return True


def _in_target(node: SceneYaml, objects: SceneObjects) -> SuccessPredicate:
    target = _object(node["target"], objects, _container, "a container")
    ident = _object(node["object"], objects, _anything, "an object")
    if ident == target:
        raise node["object"].fail(f"'{ident}' cannot be in itself")
    return InTarget(ident, target)


def _beads(node: SceneYaml, objects: SceneObjects) -> SuccessPredicate:
    ident = _object(node["object"], objects, lambda s: isinstance(s.fixture, BeadsSpec),
                    "a cup of beads")
    return BeadsInTarget(ident, _object(node["target"], objects, _container, "a container"))


def _cap(node: SceneYaml, objects: SceneObjects) -> SuccessPredicate:
    return CapTurned(_object(node["object"], objects,
                             lambda s: isinstance(s.fixture, ScrewCapSpec), "a screw cap"))


def _button(node: SceneYaml, objects: SceneObjects) -> SuccessPredicate:
    return ButtonPressed(_object(node["object"], objects,
                                 lambda s: isinstance(s.fixture, PushButtonSpec),
                                 "a push button"))


def _fold(node: SceneYaml, objects: SceneObjects) -> SuccessPredicate:
    ident = _object(node["object"], objects, lambda s: s.body == "cloth", "a cloth")
    return EdgeFolded(ident, node.get("edge", "any").choice(EDGES))


def _cone(spec: ObjectSpec) -> bool:
    return spec.kappa.shape == "conical"


def _stack(node: SceneYaml, objects: SceneObjects) -> SuccessPredicate:
    upper = _object(node["object"], objects, _cone, "a cone")
    lower = _object(node["target"], objects, _cone, "a cone")
    if upper == lower:
        raise node["target"].fail(f"'{upper}' cannot be stacked on itself")
    return ConeStacked(upper, lower)


def _sequence(node: SceneYaml, objects: SceneObjects) -> SuccessPredicate:
    steps = node["steps"].sequence()
    if not steps:
        raise node["steps"].fail("a sequence needs at least one step")
    return Sequence(tuple(read_predicate(step, objects) for step in steps))


#: Every success predicate by name.
PREDICATES: dict[str, PredicateKind] = {kind.name: kind for kind in (
    PredicateKind("in_target", ("object", "target"),
                  "object's centre of mass inside the target container's hollow", _in_target),
    PredicateKind("cap_turned", ("object",),
                  "screw cap turned past its fixture's unscrew angle", _cap),
    PredicateKind("button_pressed", ("object",),
                  "push button pressed past its fixture's depth", _button),
    PredicateKind("beads_in_target", ("object", "target"),
                  "at least 80 % of the cup's beads inside the target", _beads),
    PredicateKind("edge_folded", ("object", "edge"),
                  "towel edge within 3 cm of its centre line", _fold),
    PredicateKind("cone_stacked", ("object", "target"),
                  "cone on cone, axes within 1.5 cm", _stack),
    PredicateKind("sequence", ("steps",), "every step, in order", _sequence),
)}


def predicate_kind(name: str) -> PredicateKind:
    """The registry entry `name`.

    Raises:
        UnknownPredicateError: no such predicate (the known ones listed).
    """
    if name not in PREDICATES:
        raise UnknownPredicateError(name, PREDICATES)
    return PREDICATES[name]


def read_predicate(node: SceneYaml, objects: SceneObjects,
                   extra: tuple[str, ...] = ()) -> SuccessPredicate:
    """The predicate a YAML mapping `{predicate: NAME, ...parameters}` describes, checked
    against the scene's `objects`; `extra` keys are allowed besides (e.g. `task`).

    Raises:
        SceneFileError: an unknown predicate or parameter, or a parameter naming an object
            the scene lacks or of the wrong kind (file and field named, choices listed).
    """
    name = node["predicate"].text()
    if name not in PREDICATES:
        raise node["predicate"].fail(f"unknown success predicate '{name}'; known: "
                                     f"{choices(PREDICATES)}")
    kind = PREDICATES[name]
    node.only(("predicate", *kind.fields, *extra))
    return kind.build(node, objects)
