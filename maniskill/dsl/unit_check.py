"""Checks of written quantities: a length or an angle where one is due, ranges in order.

Each check reports what is wrong to the sink and says whether the quantity may be used.
"""

from maniskill.dsl import ast
from maniskill.dsl import vocabulary as vocab
from maniskill.dsl.diagnostic_sink import DiagnosticSink
from maniskill.dsl.source_pos import SourcePos


def check_length(q: ast.Quantity | ast.QuantityRange, what: str, sink: DiagnosticSink) -> bool:
    """Whether `q` (named `what` in the message) is written in a length unit."""
    return _check_unit(q, what, "a length", vocab.LENGTH_UNITS, sink)


def check_angle(q: ast.Quantity | ast.QuantityRange, what: str, sink: DiagnosticSink) -> bool:
    """Whether `q` (named `what` in the message) is written in an angle unit."""
    return _check_unit(q, what, "an angle", vocab.ANGLE_UNITS, sink)


def check_ordered(low: float, high: float, pos: SourcePos, what: str, sink: DiagnosticSink
                  ) -> None:
    """Reports a range `low .. high` that is not 0 <= low <= high."""
    if low < 0 or high < low:
        sink.error(pos, f"{what} must satisfy 0 <= low <= high; got {low:g} .. {high:g}")


def _check_unit(q: ast.Quantity | ast.QuantityRange, what: str, kind: str,
                units: tuple[str, ...], sink: DiagnosticSink) -> bool:
    if q.unit not in units:
        sink.error(q.pos, f"{what} must be {kind}; unit {q.unit!r} is not one of "
                   f"{', '.join(units)}")
        return False
    return True
