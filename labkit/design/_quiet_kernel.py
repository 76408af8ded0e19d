"""The compiled quiet-tick stretch of :mod:`labkit.design.quiet_ticks` (numba).

:func:`stretch` runs control ticks of one simulated trial while nothing written in Python is
due: it is the trial controller's tick (:meth:`labkit.study.trial_controller.TrialController.step`)
restricted to what such a tick does — robot state, task state, moving goals, the inference, the
command through the safety stage and the kinematic robot's integration. The arithmetic is the
loop objects' own: the inference, goal distance, forgetting progress and moving goals' targets
are :mod:`labkit.autonomy.kernel`'s functions, which :class:`~labkit.autonomy.SharedAutonomy`
and :class:`~labkit.protocol.tasks.Task` call, and the orientation is
:mod:`labkit.devices.robot.pose`'s compiled :func:`~labkit.devices.robot.pose.quat_to_rotvec`
and :func:`~labkit.devices.robot.pose.turned`, which the kinematic robot calls; the few sums
written here (the speed limits, the workspace walls) are the safety stage's, in its order.
So each tick's numbers are the loop's bit for bit, and every threshold is decided alike.

Before a tick changes anything, the kernel checks whether the tick would do more than that:
a decision or a frame due, the time limit, the goal reached, forgetting due, a prompt, a
non-finite value, a speed or workspace clip, a watchdog stop. If so it stops *before* the tick
and returns how many ticks it ran; the trial controller then runs that tick itself.
"""

from __future__ import annotations

import math

import numpy as np

from labkit.autonomy.kernel import compiled, infer, path_targets, sq_distance
from labkit.devices.robot.pose import quat_to_rotvec, turned

# Indices into the float constants (``fc``) and the integer constants (``ic``) of a stretch.
F_NEXT_DECISION_S, F_TIME_LIMIT_S, F_TOLERANCE_SQ, F_LAST_PROMPT_T, F_REFRACTORY_S = 0, 1, 2, 3, 4
F_SIGMA, F_BETA, F_HORIZON, F_MAX_SPEED, F_REACH, F_DEADBAND_SQ = 5, 6, 7, 8, 9, 10
F_HUMAN_WEIGHT, F_ROBOT_WEIGHT, F_DT, F_MAX_LINEAR, F_MAX_ANGULAR = 11, 12, 13, 14, 15
F_LO, F_HI, F_ORIENTATION_WEIGHT, F_FORGET_AT_S, F_FORGET_COVERED, F_START_DISTANCE = (
    16,
    19,
    22,
    23,
    24,
    25,
)
F_PROMPT_GATE, F_ROT_REACH = 26, 27
N_FLOAT = 28
I_FIRST_NS, I_PERIOD_NS, I_START_NS, I_QUIET_UNTIL_NS, I_LAYOUT, I_MOVING = 0, 1, 2, 3, 4, 5
I_FORGETTING, I_LOOKAHEAD, I_ROBOT_NS, I_LAST_COMMAND_NS, I_TIMEOUT_NS, I_ROBOT_DT_NS = (
    6,
    7,
    8,
    9,
    10,
    11,
)
I_END_AT_GOAL, I_ASSISTANCE, I_CRITICALITY, I_BELIEF_LAW = 12, 13, 14, 15
N_INT = 16
#: ``I_LAYOUT``: the task state is the position, the whole pose, or a selection of the pose.
LAYOUT_POSITION, LAYOUT_POSE, LAYOUT_SELECTED = 0, 1, 2
#: ``I_FORGETTING``: none (or applied), at a trial time, at a fraction of the way.
FORGET_NONE, FORGET_AT_TIME, FORGET_AT_PROGRESS = 0, 1, 2


@compiled
def stretch(
    fc,
    ic,
    select,
    command_scale,
    final_target,
    a_h,
    p,
    q,
    log_belief,
    belief,  # type: ignore[no-untyped-def]
    goals,
    dense,
    dense_flat,
    dense_sq,
    dense_last,
    velocity,
    out_s,
    out_belief,
    out_taught,
    out_critical,
):
    """Run quiet ticks from ``ic[I_FIRST_NS]`` on; ``(ticks run, critical ticks)``.

    State updated in place after each tick: the robot's position ``p`` (3,), orientation ``q``
    (x, y, z, w), time ``ic[I_ROBOT_NS]``, last command ``ic[I_LAST_COMMAND_NS]`` and last
    safe twist ``velocity`` (6,); the belief ``log_belief``, ``belief`` (G,); the moving
    goals ``goals`` (G, D). Per tick ``k``: the state ``out_s[k]``, the belief
    ``out_belief[k]``, whether it taught the inference ``out_taught[k]`` and whether it was
    critical ``out_critical[k]``. At most ``len(out_taught)`` ticks.
    """
    n_goals, dim = goals.shape
    first_ns, period_ns, start_ns = ic[I_FIRST_NS], ic[I_PERIOD_NS], ic[I_START_NS]
    layout, end_at_goal, forgetting = ic[I_LAYOUT], ic[I_END_AT_GOAL], ic[I_FORGETTING]
    dt, w_or = fc[F_DT], fc[F_ORIENTATION_WEIGHT]
    s = np.empty(dim)
    pose = np.empty(6)
    twist = np.empty(6)
    new_goals = np.empty((n_goals, dim))
    rotation = np.empty(dim, dtype=np.bool_)  # the split clip's rotations (Task.rotation_mask)
    for j in range(dim):
        rotation[j] = select[j] >= 3
    critical_ticks = 0
    for k in range(out_taught.shape[0]):
        t_ns = first_ns + k * period_ns
        t_s = (t_ns - start_ns) / 1e9
        # Something in Python is due: a participant's decision, a frame, the time limit.
        if t_ns >= ic[I_QUIET_UNTIL_NS] or t_s >= fc[F_NEXT_DECISION_S]:
            return k, critical_ticks
        if t_s >= fc[F_TIME_LIMIT_S]:
            return k, critical_ticks
        robot_ns = ic[I_ROBOT_NS]
        # The watchdog (RobotBase.state and .command). It cannot fire here, the twin's time
        # being one period after its last command; checked so no tick it stops runs here.
        if robot_ns - ic[I_LAST_COMMAND_NS] > ic[I_TIMEOUT_NS]:
            return k, critical_ticks
        # 2. robot state -> task state (Task.state_from_pose)
        if layout == LAYOUT_POSITION:
            for j in range(3):
                s[j] = p[j]
        else:
            rotvec = quat_to_rotvec((q[0], q[1], q[2], q[3]))
            for j in range(3):
                pose[j] = p[j]
                pose[3 + j] = rotvec[j] * w_or
            for j in range(dim):
                s[j] = pose[j] if layout == LAYOUT_POSE else pose[select[j]]
        # |s - final target|^2, for the goal (9., looked at first: it depends on this tick's
        # state only) and for forgetting by progress, as Task and the controller compute it.
        dist_sq = sq_distance(s, final_target)
        if end_at_goal and dist_sq <= fc[F_TOLERANCE_SQ]:
            return k, critical_ticks
        # 3. moving goals (Task.goals_at) and forgetting (Task.forgetting_due)
        if ic[I_MOVING]:
            targets = path_targets(
                dense, dense_flat, dense_sq, dense_last, ic[I_LOOKAHEAD], s, new_goals
            )
        else:
            targets = goals
        if forgetting == FORGET_AT_TIME and t_s >= fc[F_FORGET_AT_S]:
            return k, critical_ticks
        if forgetting == FORGET_AT_PROGRESS:
            covered = fc[F_START_DISTANCE] - math.sqrt(dist_sq)
            if covered >= fc[F_FORGET_COVERED]:
                return k, critical_ticks
        # 4. inference (eqs. 1-5), then the prompt gate of SharedAutonomy.step
        updated, new_log, new_belief, _, a, crit, speed_sq = infer(
            log_belief,
            belief,
            targets,
            s,
            a_h,
            fc[F_BETA],
            fc[F_HORIZON],
            fc[F_MAX_SPEED],
            fc[F_REACH],
            fc[F_DEADBAND_SQ],
            fc[F_HUMAN_WEIGHT],
            fc[F_ROBOT_WEIGHT],
            ic[I_ASSISTANCE],
            ic[I_CRITICALITY],
            fc[F_ROT_REACH],
            rotation,
            ic[I_BELIEF_LAW],
        )
        if not (math.isfinite(crit) and math.isfinite(speed_sq)):
            return k, critical_ticks
        critical = crit > fc[F_SIGMA]
        if crit > fc[F_PROMPT_GATE] and t_s - fc[F_LAST_PROMPT_T] >= fc[F_REFRACTORY_S]:
            return k, critical_ticks
        # 5. the command (Task.command_from_action) through the safety stage
        twist[:] = 0.0
        for j in range(dim):
            twist[select[j]] = a[j] * command_scale[j]
        for j in range(6):
            if not math.isfinite(twist[j]):
                return k, critical_ticks
        vx, vy, vz, wx, wy, wz = twist[0], twist[1], twist[2], twist[3], twist[4], twist[5]
        if math.sqrt(vx * vx + vy * vy + vz * vz) > fc[F_MAX_LINEAR]:
            return k, critical_ticks
        if math.sqrt(wx * wx + wy * wy + wz * wz) > fc[F_MAX_ANGULAR]:
            return k, critical_ticks
        for j in range(3):
            reach = p[j] + twist[j] * dt
            if reach > fc[F_HI + j] or reach < fc[F_LO + j]:
                return k, critical_ticks
        # A quiet tick: commit it (the kinematic robot's _apply, the watchdog, the inference).
        for j in range(3):
            p[j] += twist[j] * dt
        if wx or wy or wz:
            q[0], q[1], q[2], q[3] = turned((q[0], q[1], q[2], q[3]), wx * dt, wy * dt, wz * dt)
        ic[I_LAST_COMMAND_NS] = robot_ns
        ic[I_ROBOT_NS] = robot_ns + ic[I_ROBOT_DT_NS]
        velocity[:] = twist
        if ic[I_MOVING]:
            goals[:, :] = new_goals
        if updated:
            log_belief[:] = new_log
            belief[:] = new_belief
        out_s[k, :] = s
        out_belief[k, :] = belief
        out_taught[k] = updated
        out_critical[k] = critical
        if critical:
            critical_ticks += 1
    return out_taught.shape[0], critical_ticks
