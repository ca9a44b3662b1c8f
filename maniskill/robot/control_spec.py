"""robot.yaml's `control` section: the joint servos, the grippers' drive, the loop timing.

Every arm and torso joint is driven as on the robot: a position servo (stiffness `kp`)
plus a velocity servo (`kv`) that takes the trajectory's velocity as feed-forward, so the
joint torque is `kp·(q_ref - q) + kv·(q̇_ref - q̇)` (plus gravity compensation), clamped
to the joint's motor effort from the facts. Each finger has a position servo whose force
is capped at `FingerDrive.force`: the gripper squeezes with at most that force. Armature
(the motor's reflected rotor inertia) and damping (viscous joint friction) are joint
properties of the model. The physics steps at `timestep`; the controller sends new
setpoints `rate` times a second (a whole number of physics steps apart).
"""

from dataclasses import dataclass


@dataclass(frozen=True)
class JointGains:
    """One joint's servo and passive properties.

    `kp` [N·m/rad or N/m], `kv` [N·m·s/rad or N·s/m], `armature` [kg·m² or kg],
    `damping` [N·m·s/rad or N·s/m].
    """

    kp: float
    kv: float
    armature: float
    damping: float


@dataclass(frozen=True)
class FingerDrive:
    """Each finger's position servo (`gains`; `kv` acts on the finger's velocity) and the
    largest force [N] it pushes with (`force`, at most the finger motor's effort)."""

    gains: JointGains
    force: float

    @property
    def squeeze_m(self) -> float:
        """How far past closed [m] a closing finger is aimed: far enough that its servo
        pushes with the full force however thin the object it stops on, as a
        current-limited gripper squeezes (at the force over kp the servo saturates; 1 mm
        more)."""
        return self.force / self.gains.kp + 0.001


@dataclass(frozen=True)
class ControlSpec:
    """The physics step [s], the control rate [Hz], gains per servoed joint (full names:
    every arm and torso joint) and the fingers' drive."""

    timestep: float
    rate: float
    joints: dict[str, JointGains]
    fingers: FingerDrive

    @property
    def period(self) -> float:
        """The control period [s]: `steps_per_control` physics steps."""
        return self.steps_per_control * self.timestep

    @property
    def steps_per_control(self) -> int:
        """Physics steps between two setpoints (robot_spec checks it is a whole number)."""
        return max(1, round(1.0 / (self.rate * self.timestep)))
