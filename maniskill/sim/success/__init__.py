"""Success predicates of the paper's suites: the only code that reads object poses from the
simulator (docs/scenes.md, "Success predicates")."""

from maniskill.sim.success.beads_in_target_predicate import BEADS_FRACTION, BeadsInTarget
from maniskill.sim.success.button_pressed_predicate import ButtonPressed
from maniskill.sim.success.cap_turned_predicate import CapTurned
from maniskill.sim.success.cone_stacked_predicate import STACK_OFFSET, ConeStacked
from maniskill.sim.success.container_hollow import ContainerHollow, hollow_of
from maniskill.sim.success.edge_folded_predicate import EDGES, FOLD_DISTANCE, EdgeFolded
from maniskill.sim.success.in_target_predicate import IN_TARGET_DISTANCE, InTarget
from maniskill.sim.success.sequence_predicate import Sequence, SuccessProgress
from maniskill.sim.success.success_errors import PredicateWorldError, UnknownPredicateError
from maniskill.sim.success.success_predicate import SuccessPredicate
from maniskill.sim.success.success_registry import (
    PREDICATES,
    PredicateKind,
    predicate_kind,
    read_predicate,
)
from maniskill.sim.success.success_result import SuccessResult
from maniskill.sim.success.task_success import TaskSuccess, read_task_success

__all__ = [
    "BEADS_FRACTION",
    "EDGES",
    "FOLD_DISTANCE",
    "IN_TARGET_DISTANCE",
    "PREDICATES",
    "STACK_OFFSET",
    "BeadsInTarget",
    "ButtonPressed",
    "CapTurned",
    "ConeStacked",
    "ContainerHollow",
    "EdgeFolded",
    "InTarget",
    "PredicateKind",
    "PredicateWorldError",
    "Sequence",
    "SuccessPredicate",
    "SuccessProgress",
    "SuccessResult",
    "TaskSuccess",
    "UnknownPredicateError",
    "hollow_of",
    "predicate_kind",
    "read_predicate",
    "read_task_success",
]
