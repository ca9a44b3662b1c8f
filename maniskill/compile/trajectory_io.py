"""The Trajectory artifact: a YAML summary (apiVersion maniskill/v1, kind Trajectory) and an
NPZ beside it with the dense samples, both written atomically and deterministically.

The YAML names the joints, the duration [s], the sample count, the control rate [Hz], the
limits used, the gripper events, the source (step, skill, arm, artifact hashes) and the
NPZ's file name and `sha256:` digest; the NPZ holds `times`, `positions`, `velocities`,
`accelerations`. The NPZ is a zip written member by member with a fixed timestamp, so
equal trajectories give equal bytes (numpy's own savez stamps the current time).
"""

import hashlib
import io
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from maniskill.artifacts.atomic_write import write_atomic, write_atomic_bytes
from maniskill.artifacts.yaml_io import ArtifactFileError, dump_yaml, read_yaml
from maniskill.compile.trajectory import GripperEvent, JointLimitsUsed, Trajectory

API_VERSION = "maniskill/v1"
KIND = "Trajectory"
ARRAYS = ("times", "positions", "velocities", "accelerations")
_ZIP_TIME = (1980, 1, 1, 0, 0, 0)


class TrajectoryFileError(ArtifactFileError):
    """A trajectory artifact that cannot be read: the file and the problem."""


@dataclass(frozen=True)
class TrajectoryFiles:
    """Where a trajectory was written: the YAML summary and the NPZ samples."""

    summary: Path
    samples: Path


def npz_bytes(trajectory: Trajectory) -> bytes:
    """The dense samples as NPZ bytes (deterministic)."""
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_DEFLATED) as archive:
        for name in ARRAYS:
            member = io.BytesIO()
            np.lib.format.write_array(
                member, np.ascontiguousarray(getattr(trajectory, name)), allow_pickle=False
            )
            info = zipfile.ZipInfo(f"{name}.npy", date_time=_ZIP_TIME)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            archive.writestr(info, member.getvalue())
    return buffer.getvalue()


def summary(trajectory: Trajectory, samples_file: str, samples_sha: str) -> dict[str, Any]:
    """The YAML summary's document (keys in a fixed order)."""
    limits = trajectory.limits
    return {
        "apiVersion": API_VERSION,
        "kind": KIND,
        "source": {
            "step": trajectory.step,
            "skill": trajectory.skill,
            "arm": trajectory.arm,
            "artifact_hashes": dict(trajectory.artifact_hashes),
        },
        "joint_names": list(trajectory.joint_names),
        "duration_s": round(trajectory.duration, 9),
        "sample_count": trajectory.sample_count,
        "control_rate_hz": trajectory.control_rate,
        "limits": {
            "speed_scale": limits.speed_scale,
            "toppra_fraction": limits.toppra_fraction,
            "joints": {
                name: {"velocity": v, "acceleration": a}
                for name, v, a in zip(
                    trajectory.joint_names, limits.velocity, limits.acceleration, strict=True
                )
            },
        },
        "gripper_events": [
            {"time_s": e.time, "arm": e.arm, "action": e.action, "opening_m": e.opening_m}
            for e in trajectory.gripper_events
        ],
        "samples": {"file": samples_file, "sha256": samples_sha, "arrays": list(ARRAYS)},
    }


def write_trajectory(trajectory: Trajectory, folder: Path, name: str) -> TrajectoryFiles:
    """Writes `folder/name.yaml` and `folder/name.npz`, the NPZ first (each atomically).

    Raises:
        OSError: the folder cannot be created or written.
    """
    data = npz_bytes(trajectory)
    sha = "sha256:" + hashlib.sha256(data).hexdigest()
    samples = folder / f"{name}.npz"
    summary_path = folder / f"{name}.yaml"
    text = dump_yaml(summary(trajectory, samples.name, sha))
    write_atomic_bytes(samples, data)
    write_atomic(summary_path, text)
    return TrajectoryFiles(summary_path, samples)


def read_trajectory(path: Path) -> Trajectory:
    """Reads a trajectory artifact from its YAML summary (the NPZ beside it).

    Raises:
        TrajectoryFileError: a file is missing or malformed, the kind or apiVersion is not
            this one's, or the NPZ's digest differs from the summary's.
    """
    document = read_yaml(path, TrajectoryFileError)
    if (
        not isinstance(document, dict)
        or document.get("kind") != KIND
        or document.get("apiVersion") != API_VERSION
    ):
        raise TrajectoryFileError(path, f"not a {API_VERSION} {KIND} document")
    try:
        samples_path = path.parent / document["samples"]["file"]
        data = samples_path.read_bytes()
        digest = "sha256:" + hashlib.sha256(data).hexdigest()
        if digest != document["samples"]["sha256"]:
            raise TrajectoryFileError(
                samples_path,
                f"digest {digest} differs from the summary's {document['samples']['sha256']}",
            )
        with np.load(io.BytesIO(data), allow_pickle=False) as archive:
            arrays = {name: np.array(archive[name]) for name in ARRAYS}
        joints = document["limits"]["joints"]
        names = tuple(document["joint_names"])
        limits = JointLimitsUsed(
            tuple(float(joints[j]["velocity"]) for j in names),
            tuple(float(joints[j]["acceleration"]) for j in names),
            float(document["limits"]["speed_scale"]),
            float(document["limits"]["toppra_fraction"]),
        )
        events = tuple(
            GripperEvent(float(e["time_s"]), str(e["arm"]), str(e["action"]), float(e["opening_m"]))
            for e in document["gripper_events"]
        )
        source = document["source"]
        return Trajectory(
            names,
            arrays["times"],
            arrays["positions"],
            arrays["velocities"],
            arrays["accelerations"],
            events,
            limits,
            int(source["step"]),
            str(source["skill"]),
            str(source["arm"]),
            float(document["control_rate_hz"]),
            {str(k): str(v) for k, v in source["artifact_hashes"].items()},
        )
    except TrajectoryFileError:
        raise
    except (OSError, KeyError, TypeError, ValueError, zipfile.BadZipFile) as error:
        raise TrajectoryFileError(path, f"malformed: {type(error).__name__}: {error}") from None
