"""The checks before a person's session: are its devices ready, does this PC keep the timing?

A layer above :mod:`labkit.study` (the checks open the session's devices and run the real trial
loop) and below the command line, which only prints them:

* :mod:`~labkit.preflight.devices` — one readiness check per device (:class:`DeviceCheck`);
* :mod:`~labkit.preflight.loop_run` — a short wall-clock run of the trial loop (:class:`LoopRun`),
  which ``labkit bench loop`` also measures with;
* :mod:`~labkit.preflight.timing` — its verdict under the protocol's deadline rule
  (:class:`TimingCheck`);
* :mod:`~labkit.preflight.run` — :func:`run_preflight`, the checks in order, whose
  :class:`PreflightResult` (:mod:`~labkit.preflight.result`)
  :func:`~labkit.study.session.run_session` requires of a wall-clock session and refuses by.

The rule that a live server needs the wall clock (:func:`refuse_live_off_the_wall_clock`) is
stated once, with the session's options (:mod:`labkit.study.session_options`), because the
options apply it when a script makes them with a live link; ``session run --live`` applies the
same function before it starts a server.
"""

from __future__ import annotations

from labkit._lazy import lazy_exports

_SOURCES = {
    name: f"labkit.preflight.{module}"
    for name, module in {
        "DeviceCheck": "devices",
        "check_devices": "devices",
        "check_robot_pose": "devices",
        "LoopRun": "loop_run",
        "run_loop": "loop_run",
        "TimingCheck": "timing",
        "TimingError": "timing",
        "check_timing": "timing",
        "judge_timing": "timing",
        "DEVICES_NOT_READY": "result",
        "PreflightResult": "result",
        "PreflightUI": "run",
        "run_preflight": "run",
    }.items()
} | {
    "PreflightError": "labkit.study.clearance",
    "refuse_live_off_the_wall_clock": "labkit.study.session_options",
}
__getattr__, __dir__ = lazy_exports(__name__, _SOURCES)

__all__ = sorted(_SOURCES)
