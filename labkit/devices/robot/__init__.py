"""Robot backends driven by end-effector velocity: ``sim``, ``pybullet``, ``franka``, plugins.

>>> from labkit.devices.robot import make_robot, Pose
>>> with make_robot("sim") as robot:
...     _ = robot.reset(Pose([0.45, -0.3, 0.4]))
...     robot.command([0.0, 0.0, 0.05, 0.0, 0.0, 0.0], dt=0.001)
...     round(float(robot.state().pose.position[2]), 5)
0.40005
"""

from labkit.devices.robot.base import DEFAULT_START_POSE, Robot, RobotBase
from labkit.devices.robot.errors import (
    BackendUnavailableError,
    CommandError,
    NotConnectedError,
    RobotError,
    UnsafeCommandError,
)
from labkit.devices.robot.factory import make_robot, robot_class, robot_kinds
from labkit.devices.robot.franka import FrankaRobot, twist_to_joint_velocity
from labkit.devices.robot.franka_twin import PandaPyTwin
from labkit.devices.robot.kinematics import resolved_rate
from labkit.devices.robot.pose import Pose, RobotState
from labkit.devices.robot.pybullet_panda import PyBulletPanda
from labkit.devices.robot.safety import DEFAULT_LIMITS, SafetyEvent, SafetyLimits, SafetyStage
from labkit.devices.robot.sim import KinematicRobot

__all__ = [
    "DEFAULT_LIMITS",
    "DEFAULT_START_POSE",
    "BackendUnavailableError",
    "CommandError",
    "FrankaRobot",
    "KinematicRobot",
    "NotConnectedError",
    "PandaPyTwin",
    "Pose",
    "PyBulletPanda",
    "Robot",
    "RobotBase",
    "RobotError",
    "RobotState",
    "SafetyEvent",
    "SafetyLimits",
    "SafetyStage",
    "UnsafeCommandError",
    "make_robot",
    "resolved_rate",
    "robot_class",
    "robot_kinds",
    "twist_to_joint_velocity",
]
