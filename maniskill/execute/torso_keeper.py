"""The torso during a run: its posture chosen before step 0 and held, chosen again between
calls where the next contact run needs it, each move executed with both arms still.

Before the first step the posture in which the arms reach the most of the program's
grounded steps is chosen (`maniskill/compile/torso_posture.py`) and the torso moves there as
a compiled, timed, validated torso-only trajectory. Between calls, both hands free (nothing
held or pinned), the steps left are chosen for again: the torso moves only where the
posture it holds misses a step of the next contact run and another reaches more of the
steps left, both arms parked first (a hand that has just let go over the box would be
dragged into it). A move there that fails a check leaves the torso where it is. The run
trace's `torso` records every choice.
"""

from collections.abc import Callable, Sequence

from maniskill.backends.backend import Backend, ExecutionFailed
from maniskill.compile.grounded_step import GroundedStep
from maniskill.compile.program_compiler import ProgramCompiler, StepFailed
from maniskill.compile.trajectory_errors import UnsafeTrajectory
from maniskill.execute.execution_state import ExecutionState
from maniskill.execute.run_failure import RunFailure, Stage
from maniskill.robot.robot_model import RobotModel

#: Φ with what the backend measures now.
Measure = Callable[[ExecutionState], ExecutionState]


class TorsoKeeper:
    """Chooses and moves the torso for one run (see the module docstring); `record` is the
    trace's `torso` once `hold` has run."""

    def __init__(self, compiler: ProgramCompiler, backend: Backend, model: RobotModel,
                 measure: Measure) -> None:
        self.compiler, self.backend, self.model, self.measure = compiler, backend, model, measure
        self.record: dict[str, object] | None = None

    def hold(self, steps: Sequence[GroundedStep], state: ExecutionState, skill: str
             ) -> ExecutionState:
        """Φ with the torso at the posture chosen for `steps` (the program's, grounded from
        the first observation), moved there before step 0 (its `skill`).

        Raises:
            RunFailure: the move fails a check (stage compile or validate) or is blocked
                (stage execute), named as step 0.
        """
        choice = self.compiler.postures.choose(steps, state.world(self.model))
        self.record = {**choice.as_dict(), "grounded_steps": len(steps), "moved": False,
                       "duration_s": 0.0, "rechosen": []}
        if steps:
            duration = self._move(steps[0], state, choice.posture, 0, skill)
            if duration is not None:
                self.record.update(moved=True, duration_s=round(duration, 4))
        return self.measure(state).with_posture(choice.posture)

    def rechoose(self, steps: Sequence[GroundedStep], run: range, state: ExecutionState,
                 index: int, skill: str) -> ExecutionState:
        """Φ after choosing again before step `index` (its `skill`), both hands free, for the
        `steps` left (grounded now), of which `run` is the next contact run."""
        world = state.world(self.model)
        choice = self.compiler.postures.choose(steps, world)
        scores = {s.posture: s for s in choice.scores}
        held, best = scores.get(state.posture or ""), scores[choice.posture]
        if not steps or held is None or best.reached <= held.reached:
            return state
        ahead = [s for s in steps if s.index in run]
        if self.compiler.postures.score(held.posture, ahead, world).reached == len(ahead):
            return state
        entry: dict[str, object] = {"before_step": index, "from": state.posture,
                                    "to": choice.posture, "why": choice.why}
        try:
            duration = self._move(steps[0], state, choice.posture, index, skill)
        except RunFailure as failure:
            entry.update(moved=False, kept=failure.evidence)
            moved = state
        else:
            entry.update(moved=True, duration_s=round(duration or 0.0, 4))
            moved = self.measure(state).with_posture(choice.posture)
        if self.record is not None:
            rechosen = self.record.setdefault("rechosen", [])
            assert isinstance(rechosen, list)
            rechosen.append(entry)
        return moved

    def _move(self, step: GroundedStep, state: ExecutionState, posture: str, index: int,
              skill: str) -> float | None:
        """Moves the torso to `posture` before `step`, both arms still; its duration [s]
        (None: it is there already).

        Raises:
            RunFailure: the move fails a check (stage compile or validate) or is blocked
                (stage execute), named as step `index`.
        """
        world = state.world(self.model)
        try:
            try:
                move = self.compiler.torso_move(step, world, posture)
                moves = [] if move is None else [move]
            except StepFailed:
                if index == 0:
                    raise
                # Between calls the hands may be just over where they let go: parked first.
                moves = self.compiler.parked_torso_move(step, world, posture)
        except StepFailed as error:
            stage = (Stage.VALIDATE if isinstance(error.__cause__, UnsafeTrajectory)
                     else Stage.COMPILE)
            raise RunFailure(index, skill, stage, error.cause) from error
        if not moves:
            return None
        duration = 0.0
        for move in moves:
            try:
                duration += float(self.backend.execute(move, None).duration)
            except ExecutionFailed as error:
                raise RunFailure(index, skill, Stage.EXECUTE,
                                 f"moving the torso to {posture}: {error}") from error
        return duration
