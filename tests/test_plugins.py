"""The plugin registry (labkit.plugins) as an installed package meets it.

Each test installs a plugin the way pip would leave it: a ``NAME-VERSION.dist-info`` folder with
a real ``METADATA`` and ``entry_points.txt`` and the plugin's module beside it, on ``sys.path``.
importlib.metadata then finds it exactly as it finds an installed distribution (pip-installing
a package into the test's venv would be slow and would outlive the test).
"""

from __future__ import annotations

import importlib
import json
import sys
import textwrap
from collections.abc import Iterator
from pathlib import Path

import pytest
from typer.testing import CliRunner

from labkit import plugins
from labkit.channels import CHANNELS, CORE_TOPICS, channel, required_topics, validate_message
from labkit.cli import app
from labkit.devices.robot import KinematicRobot, make_robot, robot_kinds
from labkit.devices.robot.errors import RobotError
from labkit.feedback import CHANNEL_TYPES, FeedbackError, FeedbackStack, recorded_topics
from labkit.protocol.model import bundled_protocol
from labkit.record.audit import audit_study
from labkit.record.provenance import recorded_plugins
from labkit.record.study_folder import create_study, open_study

runner = CliRunner()

CHIME = '''
"""A plugin channel: a chime on every prompt, recorded on /chime/cue."""
from labkit.channels import Channel
from labkit.feedback.channel import FeedbackChannel

CUE = Channel("/chime/cue", "chime.Cue", "event", "chime plugin", event_driven=True,
              schema_package="chime_plugin")


class ChimeChannel(FeedbackChannel):
    id = "chime"
    delivers_prompts = True
    alerts = True
    topics = (CUE,)

    def start(self, ctx):
        self.ctx = ctx

    def on_tick(self, index, tick, state, t_ns):
        if tick.prompt is not None:
            self.ctx.write(CUE.topic, t_ns, {"tick": index})

    def stop(self):
        pass


not_a_channel = 42
'''

CHIME_SCHEMA = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "title": "chime.Cue",
    "version": 1,
    "type": "object",
    "properties": {"tick": {"type": "integer", "minimum": 0}},
    "required": ["tick"],
    "additionalProperties": False,
}

TOY_ROBOT = """
from labkit.devices.robot.sim import KinematicRobot


class ToyRobot(KinematicRobot):
    kind = "toy"
"""


class Site:
    """A folder on ``sys.path`` into which tests "install" distributions."""

    def __init__(self, root: Path) -> None:
        self.root = root
        self.modules: set[str] = set()

    def install(
        self,
        name: str,
        version: str,
        entry_points: dict[str, dict[str, str]],
        modules: dict[str, str] | None = None,
        files: dict[str, str] | None = None,
    ) -> Path:
        """Write ``name``'s dist-info (METADATA, entry_points.txt) and its modules and files."""
        dist = self.root / f"{name.replace('-', '_')}-{version}.dist-info"
        dist.mkdir()
        (dist / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: {version}\n")
        groups = "".join(
            f"[{group}]\n" + "".join(f"{k} = {v}\n" for k, v in eps.items()) + "\n"
            for group, eps in entry_points.items()
        )
        (dist / "entry_points.txt").write_text(groups)
        for module, text in (modules or {}).items():
            package = self.root / module
            package.mkdir()
            (package / "__init__.py").write_text(textwrap.dedent(text))
            self.modules.add(module)
        for relative, text in (files or {}).items():
            (self.root / relative).write_text(text)
        importlib.invalidate_caches()
        plugins.refresh()
        return dist


@pytest.fixture
def site(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Site]:
    root = tmp_path / "site-packages"
    root.mkdir()
    monkeypatch.syspath_prepend(str(root))
    plugins.refresh()
    made = Site(root)
    yield made
    for module in made.modules:
        sys.modules.pop(module, None)
    plugins.refresh()


@pytest.fixture
def chime(site: Site) -> Site:
    site.install(
        "labkit-plugin-chime",
        "1.2.3",
        {"labkit.channels": {"chime": "chime_plugin:ChimeChannel"}},
        modules={"chime_plugin": CHIME},
        files={"chime_plugin/chime.Cue.json": json.dumps(CHIME_SCHEMA)},
    )
    return site


def _protocol_with(tmp_path: Path, channel_id: str, package: str | None = None) -> Path:
    """demo-quick with its GUI condition's channel replaced by ``channel_id``."""
    text = bundled_protocol("demo-quick").read_text()
    text = text.replace(
        "{id: gui, name: GUI, channels: [gui]}",
        f"{{id: gui, name: Other, channels: [{channel_id}]}}",
    )
    if package:
        text = text.replace(
            "  haptic: {squeeze_s: 1.0, pattern_s: 2.0, power: 7}\n",
            "  haptic: {squeeze_s: 1.0, pattern_s: 2.0, power: 7}\n"
            f"  plugin_packages: {{{channel_id}: {package}}}\n",
        )
    path = tmp_path / f"{channel_id}.yaml"
    path.write_text(text)
    return path


def test_the_builtins_are_entry_points_of_labkit_itself() -> None:
    for kind, name, target in [
        ("channels", "haptic", "labkit.feedback.haptic:HapticChannel"),
        ("robots", "sim", "labkit.devices.robot.sim:KinematicRobot"),
    ]:
        info = plugins.describe(kind, name)
        assert (info.package, info.target, info.builtin) == ("labkit", target, True)
    assert {"gui", "ar", "haptic"} <= set(CHANNEL_TYPES)
    assert CHANNEL_TYPES["ar"].id == "ar"


def test_a_plugin_channel_is_listed_loaded_and_its_topic_recorded(chime: Site) -> None:
    info = plugins.describe("channels", "chime")
    assert (info.package, info.version, info.module) == (
        "labkit-plugin-chime",
        "1.2.3",
        "chime_plugin",
    )
    assert "chime_plugin" not in sys.modules  # listing imports nothing
    stack = FeedbackStack.from_ids(["haptic", "chime"])
    assert stack.ids == ("haptic", "chime") and stack.alerts
    # Its topic joins the registry: declared after labkit's own, required, validated.
    assert recorded_topics(["chime"]) == (*CHANNELS, "/chime/cue")
    assert recorded_topics(["gui"]) == tuple(CHANNELS)
    assert required_topics(["chime"]) == CORE_TOPICS | {"/chime/cue"}
    assert channel("/chime/cue").schema["title"] == "chime.Cue"
    validate_message("/chime/cue", {"tick": 3})
    entries = plugins.provenance_entries()
    assert entries["labkit.channels:chime"] == "labkit-plugin-chime 1.2.3"
    assert entries["labkit.channels:gui"].startswith("labkit ")


def test_a_broken_plugin_is_named_with_its_error_and_the_others_load(site: Site) -> None:
    site.install(
        "labkit-plugin-broken",
        "0.1",
        {"labkit.channels": {"broken": "broken_plugin:Channel"}},
        modules={"broken_plugin": "raise ImportError('needs libsmell, which is missing')"},
    )
    result = runner.invoke(app, ["plugins", "list", "--json"])
    assert result.exit_code == 2, result.output
    rows = {(r["kind"], r["name"]): r for r in json.loads(result.stdout)}
    broken = rows[("channels", "broken")]
    assert broken["loads"] is False and broken["package"] == "labkit-plugin-broken"
    assert "needs libsmell, which is missing" in broken["error"]
    assert all(rows[("channels", c)]["loads"] for c in ("gui", "ar", "haptic"))
    assert rows[("robots", "sim")]["loads"] and rows[("robots", "sim")]["package"] == "labkit"
    with pytest.raises(FeedbackError, match=r"'broken' \(labkit-plugin-broken 0.1.*failed to load"):
        FeedbackStack.from_ids(["broken"])
    text = runner.invoke(app, ["plugins", "list"])
    assert "error: the labkit.channels plugin 'broken'" in text.output
    assert "labkit.feedback.gui:GuiChannel" in text.output


def test_an_entry_point_that_is_not_its_channel_is_refused(chime: Site) -> None:
    chime.install(
        "labkit-plugin-odd",
        "0.1",
        {
            "labkit.channels": {
                "odd": "chime_plugin:not_a_channel",
                "bell": "chime_plugin:ChimeChannel",
            }
        },
    )
    with pytest.raises(FeedbackError, match="expected a FeedbackChannel subclass with id = 'odd'"):
        FeedbackStack.from_ids(["odd"])
    with pytest.raises(FeedbackError, match="with id = 'bell'"):  # its id is chime
        FeedbackStack.from_ids(["bell"])


def test_protocol_validate_names_the_package_to_install(tmp_path: Path, site: Site) -> None:
    bare = _protocol_with(tmp_path, "chime")
    result = runner.invoke(app, ["protocol", "validate", str(bare), "--json"])
    assert result.exit_code == 2
    [problem] = json.loads(result.stdout)["problems"]
    assert problem["path"] == "conditions[0].channels[0]" and problem["line"] == 11
    assert problem["message"] == (
        "no installed package provides the feedback channel 'chime'; "
        "install a package providing entry point labkit.channels:chime"
    )
    declared = _protocol_with(tmp_path / "..", "chime", "labkit-plugin-chime>=1.2")
    result = runner.invoke(app, ["protocol", "validate", str(declared)])
    assert result.exit_code == 2
    assert "install it with `pip install labkit-plugin-chime>=1.2`" in result.output
    site.install(
        "labkit-plugin-chime",
        "1.2.3",
        {"labkit.channels": {"chime": "chime_plugin:ChimeChannel"}},
        modules={"chime_plugin": CHIME},
        files={"chime_plugin/chime.Cue.json": json.dumps(CHIME_SCHEMA)},
    )
    result = runner.invoke(app, ["protocol", "validate", str(declared)])
    assert result.exit_code == 0, result.output


def test_a_plugin_robot_is_made_by_kind(site: Site) -> None:
    site.install(
        "labkit-robot-toy",
        "0.3",
        {"labkit.robots": {"toy": "toy_robot:ToyRobot", "fake": "toy_robot:ToyRobot"}},
        modules={"toy_robot": TOY_ROBOT},
    )
    kinds = robot_kinds()
    assert kinds[0] == "sim" and "toy" in kinds
    robot = make_robot("toy", limits={"max_linear_speed_mps": 0.1})
    assert isinstance(robot, KinematicRobot) and robot.kind == "toy"
    with pytest.raises(RobotError, match="expected a RobotBase subclass with kind = 'fake'"):
        make_robot("fake")
    with pytest.raises(RobotError, match=r"entry point labkit\.robots:ur5"):
        make_robot("ur5")


def test_audit_warns_when_a_recorded_plugin_changed_or_went_missing(
    tmp_path: Path, chime: Site
) -> None:
    study = tmp_path / "study"
    with create_study(study, _protocol_with(tmp_path, "chime")) as ledger:
        ledger.record_provenance(seeds={"session": 1})
    with open_study(study, read_only=True) as ledger:
        [row] = ledger.provenance()
        assert (
            recorded_plugins(row.packages)["labkit.channels:chime"] == "labkit-plugin-chime 1.2.3"
        )
    assert "plugin_changed" not in audit_study(study).codes()
    # An upgrade between the session and the audit: a warning, not an error.
    dist = next(chime.root.glob("labkit_plugin_chime-*.dist-info"))
    dist.joinpath("METADATA").write_text(
        "Metadata-Version: 2.1\nName: labkit-plugin-chime\nVersion: 2.0\n"
    )
    plugins.refresh()
    report = audit_study(study)
    [finding] = [p for p in report.problems if p.code == "plugin_changed"]
    assert finding.severity == "warning" and report.ok
    assert finding.detail.startswith("since the last session: plugin labkit.channels:chime")
    assert "was labkit-plugin-chime 1.2.3, is labkit-plugin-chime 2.0" in finding.detail
    # A second session under 2.0: the change is now between the study's sessions.
    with open_study(study) as ledger:
        ledger.record_provenance(seeds={"session": 2})
    [finding] = [p for p in audit_study(study).problems if p.code == "plugin_changed"]
    assert finding.detail == (
        "between the study's sessions: plugin labkit.channels:chime was "
        "labkit-plugin-chime 1.2.3, is labkit-plugin-chime 2.0"
    )
    # Uninstalled: the stored protocol still reads, the plugin's absence is named.
    _uninstall(chime, "labkit-plugin-chime")
    report = audit_study(study)
    details = [p.detail for p in report.problems if p.code == "plugin_changed"]
    assert any("labkit-plugin-chime 2.0) is recorded but not installed" in d for d in details)
    assert any("feedback channel 'chime' does not load" in d for d in details)
    assert "protocol_mismatch" not in report.codes() and report.ok


def _uninstall(site: Site, distribution: str) -> None:
    dist = next(site.root.glob(f"{distribution.replace('-', '_')}-*.dist-info"))
    for path in sorted(dist.iterdir()):
        path.unlink()
    dist.rmdir()
    plugins.refresh()


def test_a_session_whose_plugin_went_missing_is_refused_before_it_runs(
    tmp_path: Path, chime: Site
) -> None:
    study = tmp_path / "study"
    protocol = _protocol_with(tmp_path, "chime", "labkit-plugin-chime")
    assert (
        runner.invoke(app, ["study", "init", str(study), "--protocol", str(protocol)]).exit_code
        == 0
    )
    assert runner.invoke(app, ["participant", "add", str(study), "P01", "--consent"]).exit_code == 0
    _uninstall(chime, "labkit-plugin-chime")
    args = ["session", "run", str(study), "P01", "--participant", "sim", "--clock", "virtual"]
    result = runner.invoke(app, [*args, "--yes"])
    assert result.exit_code == 2, result.output
    assert "install it with `pip install labkit-plugin-chime`" in " ".join(result.output.split())
    assert "Traceback" not in result.output
    assert not list((study / "recordings").iterdir())


TINY_INSTRUMENT = '''
"""A plugin instrument: two 1-3 items, scored as their sum."""
from dataclasses import dataclass

from labkit.protocol.instrument import Score, check_answers
from labkit.protocol.questionnaire import Item, ResponseFormat, Scale

FORMAT = ResponseFormat(1, 3, 1, ("no", "yes"))


@dataclass(frozen=True)
class Tiny:
    id: str = "tiny"
    name: str = "Tiny"
    citation: str = "Nobody (2026)."

    @property
    def scales(self):
        items = (Item("tiny_1", "tiny", "One?", response=FORMAT),
                 Item("tiny_2", "tiny", "Two?", response=FORMAT))
        return (Scale("tiny", "Tiny", items),)

    @property
    def scores(self):
        return (Score("tiny", "Tiny (2-6)", "points", 2, 6, ("tiny_1", "tiny_2"), True),)

    def item_score(self, item_id, answer):
        return float(answer)

    def score(self, answers):
        check_answers(self, answers)
        return {"tiny": float(answers["tiny_1"] + answers["tiny_2"])}


TINY = Tiny()
WRONG_ID = Tiny(id="other")
'''

CUES_MEASURE = '''
"""A plugin measure: prompts delivered per minute of trial."""
import math


class PerMinute:
    name = "prompts_per_min"
    unit = "1/min"
    label = "Prompts per minute (1/min)"
    definition = "prompts delivered per minute of trial time"
    missing = "the trial lasted no time"
    decimals = 2

    def compute(self, records):
        ticks = records.ticks
        minutes = (float(ticks["t_s"].iloc[-1]) - float(ticks["t_s"].iloc[0])) / 60.0
        delivered = int(records.prompts["delivered"].sum())
        return delivered / minutes if minutes > 0 else math.nan


PER_MINUTE = PerMinute()
'''


def test_instruments_and_measures_are_listed_as_plugins_beside_the_channels() -> None:
    result = runner.invoke(app, ["plugins", "list", "--json"])
    rows = {(r["kind"], r["name"]): r for r in json.loads(result.stdout)}
    for name in ("nasa_tlx", "sus", "godspeed"):
        row = rows[("instruments", name)]
        assert row["package"] == "labkit" and row["loads"], row
    from labkit.record.measures import MEASURES

    # every measure of labkit's registry is a labkit.measures entry point, and nothing else
    builtin = {
        name for (kind, name), r in rows.items() if kind == "measures" and r["package"] == "labkit"
    }
    assert builtin == set(MEASURES)
    assert all(plugins.load("measures", name) is MEASURES[name] for name in MEASURES)
    entries = plugins.provenance_entries()
    assert entries["labkit.instruments:sus"].startswith("labkit ")
    assert entries["labkit.measures:trial_time_s"].startswith("labkit ")


def test_a_plugin_instrument_is_validated_loaded_and_scored(tmp_path: Path, site: Site) -> None:
    from labkit.protocol.instrument import load_instrument
    from labkit.protocol.model import load_protocol, validate_protocol

    text = bundled_protocol("demo-quick").read_text()
    text = text.replace(
        "questionnaire:\n",
        "questionnaire:\n  instruments: [tiny]\n"
        "  plugin_packages: {tiny: labkit-instrument-tiny}\n",
        1,
    )
    path = tmp_path / "tiny.yaml"
    path.write_text(text)
    [problem] = validate_protocol(path)
    assert problem.message.endswith("install it with `pip install labkit-instrument-tiny`")
    site.install(
        "labkit-instrument-tiny",
        "0.2",
        {"labkit.instruments": {"tiny": "tiny_plugin:TINY", "odd": "tiny_plugin:WRONG_ID"}},
        modules={"tiny_plugin": TINY_INSTRUMENT},
    )
    assert validate_protocol(path) == []
    questionnaire = load_protocol(path).questionnaire
    [tiny] = questionnaire.instruments
    assert [i.id for i in questionnaire.asked_items()][-2:] == ["tiny_1", "tiny_2"]
    assert tiny.score({"tiny_1": 3, "tiny_2": 2}) == {"tiny": 5.0}
    recorded = plugins.provenance_entries()
    assert recorded["labkit.instruments:tiny"] == "labkit-instrument-tiny 0.2"
    with pytest.raises(plugins.PluginLoadError, match="has id 'other', not its entry point's name"):
        load_instrument("odd")
    # the audit's comparison of a study's record with what is installed now
    from labkit.record.provenance import plugin_changes, plugin_versions

    _uninstall(site, "labkit-instrument-tiny")
    assert plugin_changes(recorded, plugin_versions()) == [
        "plugin labkit.instruments:odd (labkit-instrument-tiny 0.2) is recorded but not installed",
        "plugin labkit.instruments:tiny (labkit-instrument-tiny 0.2) is recorded but not installed",
    ]


def test_a_plugin_measure_is_computed_from_each_trials_records(site: Site) -> None:
    import pandas as pd

    from labkit.record.measures import describe_measure, plugin_measures, trial_metrics

    site.install(
        "labkit-measure-rate",
        "1.0",
        {
            "labkit.measures": {
                "prompts_per_min": "rate_plugin:PER_MINUTE",
                "not_one": "rate_plugin:math",
            }
        },
        modules={"rate_plugin": CUES_MEASURE},
    )
    [measure] = plugin_measures(["trial_time_s", "prompts_per_min"])  # labkit's own is skipped
    assert describe_measure("prompts_per_min").unit == "1/min"
    trials = pd.DataFrame(
        {
            "trial": [1],
            "participant": ["P01"],
            "condition": ["haptic"],
            "task": ["sorting"],
            "practice": [False],
            "true_goal_index": [0],
        }
    )
    ticks = pd.DataFrame(
        {
            "trial": 1,
            "t_s": [0.0, 15.0, 30.0],
            "a_h_norm": [0.1, 0.1, 0.0],
            "critical": [False, True, False],
            "belief_0": [0.5, 0.6, 0.7],
            "belief_1": [0.5, 0.4, 0.3],
        }
    )
    prompts = pd.DataFrame(
        {"trial": [1, 1, 1], "t_s": [1.0, 9.0, 20.0], "delivered": [True, False, True]}
    )
    long = trial_metrics(trials, ticks, input_deadband=0.01, prompts=prompts, extra=[measure])
    values = long.set_index("measure")["value"]
    assert values["prompts_per_min"] == pytest.approx(2 / 0.5)  # 2 delivered in 30 s
    assert values["prompt_count"] == 2.0
    with pytest.raises(plugins.PluginLoadError, match="is not a TrialMeasure named 'not_one'"):
        plugin_measures(["not_one"])


def test_a_stale_labkit_install_is_named_as_such_not_as_a_missing_plugin(monkeypatch):
    """An editable install made before labkit's own plugins were entry points registers none
    of them: the hint says to reinstall labkit, not only to install a plugin package."""
    assert "reinstall" not in plugins.install_hint("instruments", "sus")
    monkeypatch.setattr(plugins, "_entry_points", lambda kind: {})
    hint = plugins.install_hint("instruments", "sus")
    assert hint.startswith("install a package providing entry point labkit.instruments:sus")
    assert "none of labkit's own labkit.instruments entry points is registered" in hint
    assert "pip install -e ." in hint
