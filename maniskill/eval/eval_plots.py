"""Figures of an evaluation report, as PNG files: success per unit (our rates as grouped
bars, the paper's real-robot rates as hollow markers) and Task C survival (ours as solid
lines, the paper's as dashed ones).

The eval package's one user of matplotlib: it draws on a bare Agg `Figure` (no pyplot, so
no global state and no display needed), renders into memory and writes the file atomically.
"""

import io
from pathlib import Path
from typing import TYPE_CHECKING

from maniskill.artifacts.atomic_write import write_atomic_bytes
from maniskill.eval.eval_report import (
    INSTANCE_TRANSFER,
    TASK_C_STEP_CALLS,
    EvalReport,
    ReportError,
)

if TYPE_CHECKING:
    from matplotlib.figure import Figure

#: The same colour for a method in every figure (matplotlib's default cycle).
_COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b")
_TITLES = {INSTANCE_TRANSFER: "Instance transfer", "functional": "Functional",
           "long_horizon": "Long horizon"}
_DPI = 120


def _figure(width: float, height: float) -> "Figure":
    try:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
    except ImportError as error:
        raise ReportError(f"plots need matplotlib, which is not installed ({error}); "
                          "pip install matplotlib") from None
    figure = Figure(figsize=(width, height), dpi=_DPI)
    FigureCanvasAgg(figure)  # the Agg canvas, whatever backend pyplot would pick
    return figure


def _save(figure: "Figure", path: Path) -> None:
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=_DPI)
    write_atomic_bytes(path, buffer.getvalue())


def _colour(report: EvalReport, method: str) -> str:
    return _COLOURS[report.methods.index(method) % len(_COLOURS)]


def plot_success_by_unit(report: EvalReport, path: Path) -> None:
    """Writes a PNG of each suite's success rate per unit and method (ours, as bars; an
    instance-transfer panel also has the average, with the standard deviation as error
    bars); the paper's real-robot rates are hollow markers over the bars, and a method
    without trials of a unit is marked "n/a".

    Raises:
        ReportError: matplotlib is not installed.
        OSError: `path` cannot be written.
    """
    # A panel of one or two units still needs room for its title.
    widths = [max(2, len(t.rows) + (t.suite == INSTANCE_TRANSFER)) for t in report.suites]
    figure = _figure(max(10.0, 1.5 + 0.4 * sum(widths) * max(2, len(report.methods))), 5.6)
    axes = figure.subplots(1, len(widths), sharey=True, squeeze=False,
                           gridspec_kw={"width_ratios": widths})[0]
    step = 0.8 / len(report.methods)
    for ax, table, width in zip(axes, report.suites, widths, strict=True):
        labels = [r.unit for r in table.rows]
        ours = [dict(r.ours) for r in table.rows]
        paper = [dict(r.paper) for r in table.rows]
        if table.suite == INSTANCE_TRANSFER:
            labels.append("Average")
        for k, method in enumerate(report.methods):
            x0 = -0.4 + step * (k + 0.5)
            rates = [c[method].rate if method in c else None for c in ours]
            theirs = [c[method].rate if method in c else None for c in paper]
            errors = [0.0] * len(rates)
            if table.suite == INSTANCE_TRANSFER:
                spread, paper_spread = table.average.get(method), table.paper_average.get(method)
                rates.append(None if spread is None else spread.mean)
                errors.append(0.0 if spread is None else spread.std)
                theirs.append(None if paper_spread is None else paper_spread.mean)
            xs = [i + x0 for i in range(len(rates))]
            drawn = [(x, r, e) for x, r, e in zip(xs, rates, errors, strict=True)
                     if r is not None]
            ax.bar([x for x, _, _ in drawn], [100 * r for _, r, _ in drawn], step * 0.92,
                   color=_colour(report, method),
                   label=f"{method} (ours, simulation)" if ax is axes[0] else None)
            spread_bars = [(x, r, e) for x, r, e in drawn if e > 0]
            if spread_bars:
                ax.errorbar([x for x, _, _ in spread_bars], [100 * r for _, r, _ in spread_bars],
                            yerr=[100 * e for _, _, e in spread_bars], fmt="none", ecolor="black",
                            capsize=3, linewidth=1)
            for x, r in zip(xs, rates, strict=True):
                # A zero bar is invisible: say 0 or n/a (no trials) so that the two differ.
                if r is None or r == 0:
                    ax.text(x, 1.5, "n/a" if r is None else "0", rotation=90, ha="center",
                            va="bottom", fontsize=7, color="grey" if r is None else "black")
            marks = [(x, t) for x, t in zip(xs, theirs, strict=True) if t is not None]
            if marks:
                ax.plot([x for x, _ in marks], [100 * t for _, t in marks], linestyle="none",
                        marker="D", markersize=6, markerfacecolor="none", markeredgewidth=1.5,
                        markeredgecolor="black")
        ax.set_title(_TITLES.get(table.suite, table.suite))
        ax.set_xticks(range(len(labels)), labels, rotation=35, ha="right")
        pad = (width - len(labels)) / 2  # bars as wide in every panel
        ax.set_xlim(-0.6 - pad, len(labels) - 0.4 + pad)
        ax.set_ylim(0, 108)
        ax.grid(axis="y", alpha=0.3)
    axes[0].set_ylabel("success rate (%)")
    if report.has_paper:
        axes[0].plot([], [], linestyle="none", marker="D", markersize=6, markerfacecolor="none",
                     markeredgewidth=1.5, markeredgecolor="black", label="paper (real robot)")
    figure.suptitle("Success rate per unit", y=0.985, fontsize=12)
    figure.legend(loc="upper center", bbox_to_anchor=(0.5, 0.935),
                  ncol=len(report.methods) + 1, frameon=False)
    figure.tight_layout(rect=(0, 0, 1, 0.9))
    _save(figure, path)


def plot_task_c_survival(report: EvalReport, path: Path) -> None:
    """Writes a PNG of the share of Task C trials still going after each of the paper's 11
    steps (see `eval_report.survives`): our methods as solid lines, the paper's real-robot
    counts as dashed lines of the same colour.

    Raises:
        ReportError: the results have no Task C trials; matplotlib is not installed.
        OSError: `path` cannot be written.
    """
    survival = report.survival
    if survival is None:
        raise ReportError("no Task C trials (unit task_c) in the results: no survival to plot")
    figure = _figure(12.0, 5.0)
    ax = figure.subplots()
    steps = list(range(1, len(TASK_C_STEP_CALLS) + 1))
    pour = [i + 1 for i, (_, atomic) in enumerate(TASK_C_STEP_CALLS) if atomic is not None]
    ax.axvspan(min(pour) - 0.5, max(pour) + 0.5, color="0.92", zorder=0)
    ax.text((min(pour) + max(pour)) / 2, 1.01, "Pour (call 6)", ha="center", va="bottom",
            fontsize=9, color="0.35", transform=ax.get_xaxis_transform())
    for method in report.methods:
        colour = _colour(report, method)
        if method in survival.ours:
            n = survival.ours_trials[method]
            ax.plot(steps, [100 * k / n for k in survival.ours[method]], color=colour,
                    marker="o", linewidth=2, label=f"{method} (ours, simulation, {n} trials)")
        if method in survival.paper:
            n = survival.paper_trials
            ax.plot(steps, [100 * k / n for k in survival.paper[method]], color=colour,
                    linestyle="--", marker="s", markerfacecolor="none", linewidth=1.5,
                    label=f"{method} (paper, real robot, {n} trials)")
    ax.set_xticks(steps, [f"{s}\n{name}".strip() for s, name in zip(steps, survival.steps,
                                                                    strict=True)])
    ax.set_xlim(0.5, len(steps) + 0.5)
    ax.set_ylim(0, 105)
    ax.set_xlabel("paper step")
    ax.set_ylabel("trials still going (%)")
    ax.set_title("Task C: survival after each step", pad=18)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    figure.tight_layout()
    _save(figure, path)
