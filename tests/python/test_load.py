"""dexcube.load: files, TOML text and dicts, overrides, and the command's
messages for bad input (dexcube.ScenarioError, a ValueError)."""
import pathlib

import pytest

import dexcube
from conftest import cli, cli_error, scenario


def test_file_text_and_dict_are_the_same_scenario():
    path = scenario("uranesx.toml")
    from_file = dexcube.load(path)
    from_path = dexcube.load(pathlib.Path(path))
    text = pathlib.Path(path).read_text()
    from_text = dexcube.load(text)
    as_dict = {"mechanism": {"preset": "uranesx", "leg_length": 1, "base_radius": "7/13",
                             "platform_radius": "3/26", "units": "normalized"},
               "criteria": {"psi": [0.5, 2.0]},
               "task": {"kind": "largest_cube", "accuracy": 0.001}}
    from_dict = dexcube.load(as_dict)
    expected = cli("check", path)["scenario"]
    assert from_file.to_dict() == expected == from_path.to_dict()
    for other, name in ((from_text, "<string>"), (from_dict, "<dict>")):
        d = other.to_dict()
        assert d.pop("file") == name
        e = dict(expected)
        e.pop("file")
        d.pop("description", None)
        e.pop("description", None)
        assert d == e
    assert from_file.dimension == 2 and from_file.kind == "largest_cube"
    assert from_dict.solve(threads=2).edge == from_file.solve(threads=2).edge


def test_set_is_the_commands_set():
    path = scenario("uranesx.toml")
    s = dexcube.load(path, set={"mechanism.base_radius": "0.6", "criteria.psi": [0.5, 1.5]})
    expected = cli("check", path, "--set", "mechanism.base_radius=0.6", "--set", "criteria.psi=[0.5, 1.5]")
    assert s.to_dict() == expected["scenario"]
    assert s.to_dict()["mechanism"]["base_radius"] == "0.6"
    more = s.with_set({"task.accuracy": 0.01})
    assert more.to_dict()["task"]["accuracy"] == "0.01"


@pytest.mark.parametrize("sets", [["mechanism.base_radius=-1"], ["mechanism.base_radiu=0.6"],
                                  ["criteria.psi=[2, 1]"], ["task.kind=largest"], ["task.accuracy=abc"]])
def test_errors_carry_the_commands_message(sets):
    path = scenario("uranesx.toml")
    args = [x for a in sets for x in ("--set", a)]
    expected = cli_error("check", path, *args)
    with pytest.raises(dexcube.ScenarioError) as caught:
        dexcube.load(path, set=dict(a.split("=", 1) for a in sets))
    assert isinstance(caught.value, ValueError)
    assert str(caught.value) == expected
    assert caught.value.file == path
    assert expected.startswith(f"{path}: {caught.value.key}: ")
    assert expected.endswith(caught.value.message)


def test_missing_file_and_bad_text():
    missing = "/nonexistent/dir/scenario.toml"
    with pytest.raises(dexcube.ScenarioError) as caught:
        dexcube.load(missing)
    assert str(caught.value) == cli_error("check", missing)
    with pytest.raises(dexcube.ScenarioError, match=r"^<string>: "):
        dexcube.load("[mechanism]\npreset = 3\n")
    with pytest.raises(dexcube.ScenarioError, match=r"^<dict>: "):
        dexcube.load({"mechanism": {"preset": "orthoglide"}})
    with pytest.raises(TypeError):
        dexcube.load(42)


def test_option_errors_name_the_option():
    s = dexcube.load(scenario("uranesx.toml"))
    with pytest.raises(ValueError, match="method: unknown value 'proof'"):
        s.solve(method="proof")
    with pytest.raises(ValueError, match="samples, pattern: only method='sampling'"):
        s.solve(samples=10)
    with pytest.raises(ValueError, match="csv: only a sweep"):
        s.solve(csv="/tmp/never-written.csv")
    with pytest.raises(ValueError, match="sweep\\(\\) runs a sweep"):
        s.sweep()
    with pytest.raises(ValueError, match="points: expected an array of shape \\(n, 2\\)"):
        s.eval([[0.0, 0.0, 0.0]])
    with pytest.raises(ValueError, match="certificate"):
        s.solve(certificate="/nonexistent/dir/cert.json")
    # the command's own message for a bad --threads
    with pytest.raises(dexcube.ScenarioError) as caught:
        s.solve(threads=-2)
    assert str(caught.value) == cli_error("solve", scenario("uranesx.toml"), "--threads", "-2")
    # nothing half-written
    assert not pathlib.Path("/tmp/never-written.csv").exists()


def test_verify_needs_its_cube():
    path = scenario("uranesx.toml")
    with pytest.raises(dexcube.ScenarioError) as caught:
        dexcube.load(path).verify()
    assert str(caught.value) == cli_error("verify", path)
    with pytest.raises(dexcube.ScenarioError) as caught:
        dexcube.load(path).verify([0, 0, 0], 0.1)
    assert str(caught.value) == cli_error("verify", path, "--center", "0,0,0", "--edge", "0.1")
