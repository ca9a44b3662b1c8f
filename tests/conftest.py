"""Test-session setup shared by every test folder."""

import os

# MuJoCo offscreen rendering needs a GL backend; EGL works with Mesa on CPU-only machines.
os.environ.setdefault("MUJOCO_GL", "egl")
