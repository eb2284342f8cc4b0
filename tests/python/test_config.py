"""Scenarios from YAML, dicts and attributes: one field table behind all three, so the same
fields, the same values and the CLI's error messages."""

import copy
import pickle

import numpy as np
import pytest

import seaforce

YAML = """
name: custom
plant:
  spring_stiffness: 1.1
human:
  release_time: 0.25
controller:
  kind: ilar
  resonator:
    gain: 0.3
sim:
  duration: 0.5
"""


def test_yaml_dict_and_attributes_give_the_same_scenario(tmp_path):
    from_yaml = seaforce.Scenario.from_yaml(YAML)
    file = tmp_path / "custom.yaml"
    file.write_text(YAML)
    from_file = seaforce.load_config(file)
    from_dict = seaforce.Scenario.from_dict({
        "name": "custom",
        "plant": {"spring_stiffness": 1.1},
        "human.release_time": 0.25,
        "controller.kind": "ilar",
        "controller": {"resonator": {"gain": 0.3}},
        "sim.duration": 0.5,
    })
    by_attribute = seaforce.Scenario()
    by_attribute.name = "custom"
    by_attribute.plant.spring_stiffness = 1.1
    # An attribute sets exactly one field; a file or dict lets the nominal model follow the plant.
    by_attribute.controller.nominal.spring_stiffness = 1.1
    by_attribute.controller.kind = "ilar"
    by_attribute.controller.resonator.gain = 0.3
    # The release must stay within the run: move it before shortening the run.
    by_attribute.human.release_time = 0.25
    by_attribute.sim.duration = 0.5

    assert from_yaml == from_file == from_dict == by_attribute
    assert from_yaml.to_dict() == by_attribute.to_dict()
    assert from_dict.controller.nominal.spring_stiffness == 1.1
    assert by_attribute != seaforce.Scenario()


def test_attribute_values_have_python_types():
    s = seaforce.Scenario()
    assert isinstance(s.plant.spring_stiffness, float) and s.plant.spring_stiffness == 1.04
    assert isinstance(s.sim.plant_substeps, int) and s.sim.plant_substeps == 4
    assert s.controller.reinitialize is True
    assert s.controller.kind == "ila"
    assert s.controller.lambda1 == "auto"
    s.controller.lambda1 = 90.0
    assert s.controller.lambda1 == 90.0
    s.controller.lambda1 = None
    assert s.controller.lambda1 == "auto"
    s.plant.spring_stiffness = np.float64(1.2)
    s.sim.plant_substeps = np.int64(3)
    s.contact.enabled = np.bool_(True)
    assert (s.plant.spring_stiffness, s.sim.plant_substeps, s.contact.enabled) == (1.2, 3, True)


def test_every_field_is_an_attribute_named_as_in_the_yaml():
    s = seaforce.Scenario()
    flat = s.to_dict(flat=True)
    paths = [f.path for f in seaforce.scenario_fields()]
    assert list(flat) == paths
    for path in paths:
        node = s
        for part in path.split("."):
            node = getattr(node, part)
        assert node == flat[path] == s.get(path), path
    assert "spring_stiffness" in dir(s.plant) and "resonator" in dir(s.controller)


def test_dict_yaml_and_pickle_round_trips_preserve_every_field():
    s = seaforce.Scenario.from_yaml(YAML)
    s.controller.lambda2 = 2000.0
    s.sim.seed = 2**63 + 5
    assert seaforce.Scenario.from_dict(s.to_dict()) == s
    assert seaforce.Scenario.from_dict(s.to_dict(flat=True)) == s
    assert seaforce.Scenario.from_yaml(s.to_yaml()) == s
    assert pickle.loads(pickle.dumps(s)) == s
    assert copy.deepcopy(s) == s and copy.deepcopy(s) is not s


def test_out_of_range_value_raises_config_error_naming_the_field_and_keeps_the_scenario():
    s = seaforce.Scenario()
    with pytest.raises(seaforce.ConfigError) as error:
        s.plant.spring_stiffness = -1.0
    assert isinstance(error.value, ValueError)
    assert str(error.value) == "plant.spring_stiffness = -1 is out of range: allowed (0, 1e+06] Nm/rad"
    assert s.plant.spring_stiffness == 1.04


def test_bad_enum_and_unknown_key_messages_suggest_the_closest_name():
    s = seaforce.Scenario()
    with pytest.raises(seaforce.ConfigError, match=r"controller\.kind = 'ilarr'.*did you mean 'ilar'"):
        s.controller.kind = "ilarr"
    with pytest.raises(seaforce.ConfigError,
                       match=r"unknown key 'plant\.spring_stifness' \(did you mean 'plant\.spring_stiffness'\?\)"):
        seaforce.Scenario.from_dict({"plant": {"spring_stifness": 1.0}})
    with pytest.raises(seaforce.ConfigError, match="unknown key 'plant.spring_stifness'"):
        s.plant.spring_stifness = 1.0
    with pytest.raises(AttributeError, match="unknown key 'plant.spring_stifness'"):
        s.plant.spring_stifness  # noqa: B018
    with pytest.raises(seaforce.ConfigError, match=r"sim\.plant_substeps = '2\.5' is not an integer"):
        s.sim.plant_substeps = 2.5


def test_messages_are_the_ones_the_yaml_loader_gives():
    with pytest.raises(seaforce.ConfigError) as from_yaml:
        seaforce.Scenario.from_yaml("plant:\n  spring_stiffness: -1\n")
    with pytest.raises(seaforce.ConfigError) as from_dict:
        seaforce.Scenario.from_dict({"plant.spring_stiffness": -1})
    core = "plant.spring_stiffness = -1 is out of range: allowed (0, 1e+06] Nm/rad"
    assert str(from_yaml.value).endswith(core) and str(from_dict.value).endswith(core)
    assert str(from_dict.value).startswith("Scenario.from_dict: ")


def test_load_config_overrides_behave_like_the_cli_set(config_path):
    path = config_path("sine_hold_release.yaml")
    base = seaforce.load_config(path)
    as_dict = seaforce.load_config(path, {"plant.spring_stiffness": 1.2, "controller": {"kind": "ilar"}})
    as_strings = seaforce.load_config(path, ["plant.spring_stiffness=1.2", "controller.kind=ilar"])
    assert as_dict == as_strings != base
    assert as_dict.controller.nominal.spring_stiffness == 1.2  # the nominal model follows
    with pytest.raises(seaforce.ConfigError, match="--set 'sim.duration=-3'.*sim.duration = -3"):
        seaforce.load_config(path, ["sim.duration=-3"])
    with pytest.raises(seaforce.ConfigError, match="no_such_file.yaml"):
        seaforce.load_config(config_path("no_such_file.yaml"))


def test_update_is_all_or_nothing():
    s = seaforce.Scenario()
    with pytest.raises(seaforce.ConfigError, match="plant.spring_stiffness"):
        s.update({"sim.duration": 1.0, "plant": {"spring_stiffness": -1.0}})
    assert s == seaforce.Scenario()
    s.update({"sim.duration": 1.0, "human.release_time": 0.5})
    assert (s.sim.duration, s.human.release_time) == (1.0, 0.5)


def test_a_section_is_a_live_view_and_accepts_a_dict_or_another_section():
    s = seaforce.Scenario()
    plant = s.plant
    plant.motor_friction = 0.2
    assert s.plant.motor_friction == 0.2
    s.controller.resonator = {"frequency": 5.0, "damping": 0.5}
    assert s.controller.resonator.to_dict() == {"frequency": 5.0, "damping": 0.5, "gain": 0.2}
    other = seaforce.Scenario()
    other.plant = s.plant
    assert other.plant == s.plant and other.plant.motor_friction == 0.2
    with pytest.raises(seaforce.ConfigError, match="controller.resonator is a section"):
        s.update({"controller.resonator": 3})


def test_duplicate_and_non_string_keys_are_rejected():
    with pytest.raises(seaforce.ConfigError, match="duplicate key 'plant.spring_stiffness'"):
        seaforce.Scenario.from_dict({"plant": {"spring_stiffness": 1.0}, "plant.spring_stiffness": 2.0})
    with pytest.raises(seaforce.ConfigError, match="is not a string"):
        seaforce.Scenario.from_dict({1: 2})
    with pytest.raises(seaforce.ConfigError, match=r"plant\.spring_stiffness = \[1\] is not a scalar"):
        seaforce.Scenario.from_dict({"plant.spring_stiffness": [1]})


def test_field_table_is_exposed_with_units_and_defaults():
    fields = {f.path: f for f in seaforce.scenario_fields()}
    k = fields["plant.spring_stiffness"]
    assert (k.type, k.unit, k.default) == ("number", "Nm/rad", 1.04)
    assert fields["controller.kind"].choices == ["sm", "ism", "ila", "ilar", "stw", "pid", "pd", "adaptive"]
    assert "controller.resonator" in seaforce.scenario_sections()
