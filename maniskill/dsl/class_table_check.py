"""Checks of the class tables: offset classes and tolerance classes.

An offset class's fraction range must be in order and its floor and ceiling lengths with
0 <= floor <= ceiling; a tolerance class's position range a length range and its
orientation range an angle range, both in order. A class with a unit of the wrong kind
is left out of the table (so that a stage naming it is not reported twice).
"""

from collections.abc import Mapping

from maniskill.dsl import ast
from maniskill.dsl.diagnostic_sink import DiagnosticSink
from maniskill.dsl.unit_check import check_angle, check_length, check_ordered
from maniskill.library import OffsetClass, ToleranceClass


def check_offset_classes(decls: Mapping[str, ast.OffsetClass], sink: DiagnosticSink
                         ) -> dict[str, OffsetClass]:
    """The offset classes, by name, in metres; every problem goes to `sink`."""
    offsets: dict[str, OffsetClass] = {}
    for name, decl in decls.items():
        check_ordered(decl.fraction_low, decl.fraction_high, decl.pos, "an offset fraction",
                      sink)
        ok = check_length(decl.floor, "floor", sink) & check_length(decl.ceiling, "ceiling",
                                                                    sink)
        if ok and not 0 <= decl.floor.si <= decl.ceiling.si:
            sink.error(decl.floor.pos, f"floor must satisfy 0 <= floor <= ceiling; got "
                       f"{decl.floor.si:g} m and {decl.ceiling.si:g} m")
        if ok:
            offsets[name] = OffsetClass(name, (decl.fraction_low, decl.fraction_high),
                                        decl.floor.si, decl.ceiling.si)
    return offsets


def check_tolerance_classes(decls: Mapping[str, ast.ToleranceClass], sink: DiagnosticSink
                            ) -> dict[str, ToleranceClass]:
    """The tolerance classes, by name, in metres and degrees; every problem goes to `sink`."""
    tolerances: dict[str, ToleranceClass] = {}
    for name, tol in decls.items():
        ok = check_length(tol.position, "position tolerance", sink) & check_angle(
            tol.orientation, "orientation tolerance", sink)
        check_ordered(tol.position.low, tol.position.high, tol.position.pos,
                      "a position range", sink)
        check_ordered(tol.orientation.low, tol.orientation.high, tol.orientation.pos,
                      "an angle range", sink)
        if ok:
            tolerances[name] = ToleranceClass(name, tol.position.si, tol.orientation.si)
    return tolerances
