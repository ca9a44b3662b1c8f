"""Checks of the needs an atomic skill declares, each on its own (`needs_check` checks
them against the grasps before the skill in every rule).

A need is named once in its skill, is of one of the skill's modes (or of all), is on one
of its roles, and asks for something: at most one normal, from `vocabulary.NORMAL_NAMES`
or an angle range from a reference (as a contract's), and keypoints each described once.
"""

from dataclasses import dataclass

from maniskill.dsl import ast
from maniskill.dsl import vocabulary as vocab
from maniskill.dsl.contract_check import range_normal
from maniskill.dsl.diagnostic_sink import DiagnosticSink
from maniskill.dsl.skill_scope import SkillScope
from maniskill.library import NeedDef, NormalDef, unknown_name


@dataclass(frozen=True)
class _NeedItems:
    """What a need's items ask for, and whether they had no problem."""

    ok: bool
    normal: str | None
    part: str | None
    keypoints: tuple[tuple[str, str], ...]
    range_deg: tuple[float, float] | None = None
    reference: str | None = None


def check_need_declarations(needs: tuple[ast.Need, ...], scope: SkillScope,
                            sink: DiagnosticSink) -> tuple[NeedDef, ...]:
    """The valid needs of skill `scope`, in order; every problem goes to `sink`."""
    out: list[NeedDef] = []
    seen: dict[str, ast.Need] = {}
    for need in needs:
        label = f"need {need.name.name!r} of {scope.skill!r}"
        if need.name.name in seen:
            sink.error(need.name.pos, f"duplicate {label} (first at "
                       f"{seen[need.name.name].pos})")
            continue
        seen[need.name.name] = need
        checked = _need(need, scope, label, sink)
        if checked is not None:
            out.append(checked)
    return tuple(out)


def _need(need: ast.Need, scope: SkillScope, label: str, sink: DiagnosticSink
          ) -> NeedDef | None:
    ok = True
    if need.mode is not None and need.mode.name not in scope.modes:
        sink.error(need.mode.pos, unknown_name("mode", need.mode.name, scope.modes,
                                               f"of {scope.skill!r}"))
        ok = False
    if need.role.name not in scope.roles:
        sink.error(need.role.pos, f"{label} is on {need.role.name!r}, which is not a role of "
                   f"{scope.skill!r} ({scope.roles_listed()})")
        ok = False
    items = _items(need, label, sink)
    if not need.items:
        sink.error(need.name.pos, f"{label} asks for nothing; give a normal or a keypoint")
        ok = False
    if not ok or not items.ok:
        return None
    return NeedDef(scope.skill, need.name.name, need.mode.name if need.mode else None,
                   need.role.name, need.why, items.normal, items.keypoints, items.part,
                   pos=need.pos, range_deg=items.range_deg, reference=items.reference)


def _items(need: ast.Need, label: str, sink: DiagnosticSink) -> _NeedItems:
    ok = True
    normal: str | None = None
    ranged: NormalDef | None = None
    part: str | None = None
    keypoints: dict[str, str] = {}
    for item in need.items:
        if item.key == "normal":
            if normal is not None:
                sink.error(item.pos, f"{label} has two normals")
                ok = False
            elif isinstance(item.value, ast.RangeNormal):
                # The grasp's contract gives the tolerance; the range is checked as its own.
                ranged = range_normal(item.value, 0.0, sink)
                ok = ok and ranged is not None
            elif isinstance(item.value, ast.Ident) and item.value.name not in vocab.NORMAL_NAMES:
                sink.error(item.value.pos, unknown_name(
                    "normal", item.value.name,
                    [*vocab.NORMAL_NAMES, "<a> .. <b> deg from <reference>"]))
                ok = False
            normal = "range" if isinstance(item.value, ast.RangeNormal) else (
                item.value.name if isinstance(item.value, ast.Ident) else None)
        elif item.key == "part":
            assert isinstance(item.value, str)
            part = item.value
        else:
            assert item.name is not None and isinstance(item.value, str)
            if item.name.name in keypoints:
                sink.error(item.name.pos, f"{label} describes keypoint {item.name.name!r} "
                           "twice")
                ok = False
            keypoints[item.name.name] = item.value
    return _NeedItems(ok, normal, part, tuple(keypoints.items()),
                      ranged.range_deg if ranged else None, ranged.reference if ranged else None)
