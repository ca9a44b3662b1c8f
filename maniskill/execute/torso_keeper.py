"""The torso during a run: its posture chosen before step 0 and held, moved to another
between calls only where a contact run needs it, each move executed with both arms still.

Before the first step the posture in which the arms reach the most of the program's
grounded steps is chosen (`maniskill/compile/torso_posture.py`) and the torso moves there as
a compiled, timed, validated torso-only trajectory. The chooser's reach check is IK at the
waypoints only, so a contact run may still fail to compile in that posture. When it does
between calls (before step 0, before a call's first step, or between steps with both hands
free) and no arm pins anything, the other postures are tried, in the chooser's order for the
steps left. Each gets its own move there (the free arms parked first after step 0, since a
hand that has just let go over the box would be dragged into it; an arm that holds
something keeps it, carried along and checked against the scene with it), and the run is
compiled from where that move leaves the arms. The torso moves to the first posture in
which the run compiles; the step's pre-conditions (a held object still held) are checked
again after it. The run trace's `torso` records the choice and every move after it
(`rechosen`: before which step, from, to, why, the postures tried, what was held).
"""

from collections.abc import Callable, Sequence

from maniskill.backends.backend import Backend, ExecutionFailed
from maniskill.compile.grounded_step import GroundedStep
from maniskill.compile.program_compiler import CompiledStep, ProgramCompiler, StepFailed
from maniskill.compile.trajectory_errors import UnsafeTrajectory
from maniskill.compile.world_state import WorldState
from maniskill.exceptions import CompileError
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

    def rescue(self, run: Sequence[GroundedStep], steps_left: Sequence[GroundedStep],
               state: ExecutionState, failure: RunFailure) -> ExecutionState | None:
        """Φ with the torso moved to another posture in which the contact run `run` (from
        the step of `failure`; grounded now, between calls, nothing pinned) compiles, after
        it failed in the posture held (to compile, or on a pre-condition of reach); None
        where no posture serves.

        The other postures are tried in the order the chooser ranks them for `steps_left`,
        each with its own move there (the free arms parked first where the hands are in the
        way; what an arm holds is carried) and the run compiled from where that move leaves
        the arms."""
        index, skill = failure.step, failure.skill
        failed = ("does not compile in" if failure.stage == Stage.COMPILE
                  else f"fails at stage '{failure.stage}' in")
        world = state.world(self.model)
        choice = self.compiler.postures.choose(steps_left, world)
        ranked = sorted((s for s in choice.scores if s.posture != state.posture),
                        key=lambda s: (-s.reached, s.cost))
        tried: list[str] = []
        for score in ranked:
            try:
                moves, after = self._plan(run[0], world, score.posture, index)
                self.compiler.compile(list(run), after)
            except (RunFailure, CompileError) as error:
                tried.append(f"{score.posture}: {getattr(error, 'evidence', error)}")
                continue
            entry: dict[str, object] = {
                "before_step": index, "from": state.posture, "to": score.posture,
                "why": f"step {index} ({skill}) {failed} {state.posture}: "
                       f"{failure.evidence}", "tried": tried, "held": sorted(world.held)}
            try:
                duration = self._execute(moves, score.posture, index, skill)
            except RunFailure as blocked:
                entry.update(moved=False, kept=blocked.evidence)
                self._note(entry)
                return None
            entry.update(moved=True, duration_s=round(duration, 4))
            self._note(entry)
            return self.measure(state).with_posture(score.posture)
        self._note({"before_step": index, "from": state.posture, "to": None,
                    "why": f"step {index} ({skill}) {failed} {state.posture}, nor in any "
                           "other posture", "tried": tried, "held": sorted(world.held),
                    "moved": False})
        return None

    def _note(self, entry: dict[str, object]) -> None:
        if self.record is not None:
            rechosen = self.record.setdefault("rechosen", [])
            assert isinstance(rechosen, list)
            rechosen.append(entry)

    def _plan(self, step: GroundedStep, world: WorldState, posture: str, index: int
              ) -> tuple[list[CompiledStep], WorldState]:
        """The compiled moves to `posture` before `step` (both arms still; after step 0,
        the free arms parked first where the hands are in the way) and the world after them.

        Raises:
            RunFailure: no move passes its checks (stage compile or validate).
        """
        try:
            try:
                move = self.compiler.torso_move(step, world, posture)
                return ([] if move is None else [move]), world.with_posture(self.model, posture)
            except StepFailed:
                if index == 0:
                    raise
                # Between calls a hand may be just over where it let go: parked first.
                moves = self.compiler.parked_torso_move(step, world, posture)
                parked = world
                for arm in world.free_arms():
                    parked = parked.parked(self.model, arm)
                return moves, parked.with_posture(self.model, posture)
        except StepFailed as error:
            stage = (Stage.VALIDATE if isinstance(error.__cause__, UnsafeTrajectory)
                     else Stage.COMPILE)
            raise RunFailure(index, step.skill, stage, error.cause) from error

    def _execute(self, moves: Sequence[CompiledStep], posture: str, index: int, skill: str
                 ) -> float:
        """Executes `moves`; their duration [s].

        Raises:
            RunFailure: a move is blocked (stage execute).
        """
        duration = 0.0
        for move in moves:
            try:
                duration += float(self.backend.execute(move, None).duration)
            except ExecutionFailed as error:
                raise RunFailure(index, skill, Stage.EXECUTE,
                                 f"moving the torso to {posture}: {error}") from error
        return duration

    def _move(self, step: GroundedStep, state: ExecutionState, posture: str, index: int,
              skill: str) -> float | None:
        """Moves the torso to `posture` before `step`, both arms still; its duration [s]
        (None: it is there already).

        Raises:
            RunFailure: the move fails a check (stage compile or validate) or is blocked
                (stage execute), named as step `index`.
        """
        moves, _ = self._plan(step, state.world(self.model), posture, index)
        return self._execute(moves, posture, index, skill) if moves else None
