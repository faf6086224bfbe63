"""``apxform run``: --direct and the option flags, --manifest, --speedup, the wall clock."""

from __future__ import annotations

import pathlib

import pytest
from click.testing import CliRunner

from apxform.cli import cli

ROOT = pathlib.Path(__file__).parents[2]
LISTING = str(ROOT / "examples" / "thesis" / "listing_3_10.asl")
SINGLE_UAV = str(ROOT / "examples" / "single_uav" / "single_uav.mas2j")


def invoke(*args: str) -> tuple[int, str]:
    result = CliRunner().invoke(cli, ["run", *args])
    return result.exit_code, result.output


def kinds(output: str, *wanted: str) -> list[str]:
    """The ``--trace`` lines of the given kinds, without time and agent."""
    lines = [line.split(" ", 2)[2] for line in output.splitlines()]
    return [line for line in lines if line.split(" ", 1)[0] in wanted]


def test_direct_approach_3_reveals_b_then_d() -> None:
    code, output = invoke("--direct", "3", LISTING, "--trace")
    assert code == 0
    assert kinds(output, "reveal", "print") == [
        "reveal b",
        "print Active perception plan for b",
        "reveal d",
        "print Active perception plan for d",
        "print GOAL G2!",
    ]


@pytest.mark.parametrize("approach", ["1", "2", "3", "4", "5"])
def test_direct_and_rewritten_runs_print_the_same(approach: str) -> None:
    direct = invoke("--direct", approach, LISTING)
    rewritten = invoke("--approach", approach, LISTING)
    assert direct[0] == rewritten[0] == 0
    assert direct[1] == rewritten[1]
    assert "Active perception plan for d" in direct[1]


def test_direct_and_rewritten_traces_reveal_the_same() -> None:
    direct = invoke("--direct", "2", "--expiry", "relevant-plans", LISTING, "--trace")[1]
    rewritten = invoke("--approach", "2", "--expiry", "relevant-plans", LISTING, "--trace")[1]
    assert kinds(direct, "reveal", "print") == kinds(rewritten, "reveal", "print")


OVERRIDE = (
    "!g.\n"
    "+!g : b[ap(1000)] & false <- .print(one).\n"
    "+!g : b[ap(1000)] <- .print(two).\n"
    "+?b[ap] <- .print(reveal); +b.\n"
)


@pytest.mark.parametrize("how", ["--direct", "--approach"])
def test_an_option_flag_overrides_the_preset(tmp_path: pathlib.Path, how: str) -> None:
    # Approach 2 (expiry = time) reveals the unstamped b again for the second plan;
    # with --expiry relevant-plans (approach 1) one reveal serves both plans.
    src = tmp_path / "ag.asl"
    src.write_text(OVERRIDE)
    twice = "[ag] reveal\n[ag] reveal\n[ag] two\n"
    assert invoke(how, "2", str(src)) == (0, twice)
    assert invoke(how, "2", "--expiry", "relevant-plans", str(src)) == (0, "[ag] reveal\n[ag] two\n")


def test_direct_and_approach_together_is_a_usage_error() -> None:
    code, output = invoke("--direct", "3", "--approach", "3", LISTING)
    assert code == 2
    assert "either --approach" in output and "Traceback" not in output


def test_an_invalid_combination_names_the_violated_rule() -> None:
    code, output = invoke("--direct", "2", "--context", "one-by-one", LISTING)
    assert code == 2
    assert "grouped mode allows only context = all" in output
    code, output = invoke("--approach", "1", "--expiry", "end-of-context", LISTING)
    assert code == 2
    assert "end-of-context needs individual mode" in output


def test_a_malformed_manifest_is_a_located_error(tmp_path: pathlib.Path) -> None:
    manifest = tmp_path / "bad.ini"
    manifest.write_text("[action takeoff]\nargs = Alt\ncommand = MAV_CMD_NAV_TAKEOFF\nparam7 = Alt +\n")
    code, output = invoke(SINGLE_UAV, "--manifest", str(manifest))
    assert code == 2
    assert f"{manifest}:4:" in output and "error" in output
    assert "Traceback" not in output


def test_the_bundled_manifest_given_explicitly_flies_faster_with_speedup() -> None:
    manifest = ROOT / "apxform" / "mavlink" / "manifests" / "arducopter.ini"
    code, output = invoke(SINGLE_UAV, "--manifest", str(manifest), "--speedup", "4")
    assert code == 0
    assert output.splitlines()[-1] == "[uav] landed and disarmed: mission complete"


def test_speedup_must_be_positive() -> None:
    code, output = invoke(SINGLE_UAV, "--speedup", "0")
    assert code == 2 and "Traceback" not in output


def test_a_real_vehicle_url_selects_the_wall_clock(monkeypatch: pytest.MonkeyPatch) -> None:
    from apxform.interpreter import project
    from apxform.interpreter.clock import WallClock
    from apxform.mavlink import bridge

    seen: list[object] = []

    class Stop(Exception):
        pass

    def fake_build(specs: object, **kwargs: object) -> object:
        seen.append(kwargs["clock"])
        raise Stop

    monkeypatch.setattr(project, "build_mas", fake_build)
    env = bridge.create_environment(["udpin:127.0.0.1:0"], ["uav"], None)  # type: ignore[arg-type]
    monkeypatch.setattr(bridge, "create_environment", lambda *a, **k: env)
    result = CliRunner().invoke(cli, ["run", SINGLE_UAV, "--vehicle", "udpin:127.0.0.1:0"])
    assert isinstance(result.exception, Stop)
    assert isinstance(seen[0], WallClock)
