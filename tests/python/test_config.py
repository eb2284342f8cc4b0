"""Scenarios from YAML, dicts and attributes: one field table behind all three, so the same
fields, the same values and the CLI's error messages."""

import copy
import os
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
    # The controller fields of the scenario's kind (ila) only: the others are other laws'.
    paths = [f.path for f in seaforce.scenario_fields() if not f.kinds or "ila" in f.kinds]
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
    s.controller.kind = "ilar"  # the kind with a resonator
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
    assert fields["controller.kind"].choices == list(seaforce.controller_kinds())
    assert "controller.resonator" in seaforce.scenario_sections()


def test_a_field_given_twice_nested_and_dotted_is_rejected_in_yaml_and_in_dicts():
    with pytest.raises(seaforce.ConfigError,
                       match=r"<string>:2: duplicate field 'plant\.spring_stiffness' \(first set at line 1"):
        seaforce.Scenario.from_yaml("plant: {spring_stiffness: 1}\nplant.spring_stiffness: 5\n")
    with pytest.raises(seaforce.ConfigError, match=r"duplicate key 'plant\.spring_stiffness'"):
        seaforce.Scenario.from_dict({"plant": {"spring_stiffness": 1}, "plant.spring_stiffness": 5})


def test_text_for_a_number_is_rejected_the_same_way_in_yaml_and_in_python():
    core = ("plant.spring_stiffness = '1.5' is text (quoted in YAML, a str in Python): "
            "expected a number [Nm/rad]; write it without quotes")
    with pytest.raises(seaforce.ConfigError) as from_yaml:
        seaforce.Scenario.from_yaml('plant:\n  spring_stiffness: "1.5"\n')
    with pytest.raises(seaforce.ConfigError) as from_dict:
        seaforce.Scenario.from_dict({"plant.spring_stiffness": "1.5"})
    s = seaforce.Scenario()
    with pytest.raises(seaforce.ConfigError) as by_attribute:
        s.plant.spring_stiffness = "1.5"
    assert str(from_yaml.value) == "<string>:2: " + core
    assert str(from_dict.value) == core
    assert str(by_attribute.value) == core
    with pytest.raises(seaforce.ConfigError, match=r"contact\.enabled = 'true' is text"):
        seaforce.Scenario.from_dict({"contact.enabled": "true"})
    # A float for an integer field reads as YAML's 3.0 does.
    with pytest.raises(seaforce.ConfigError, match=r"sim\.plant_substeps = '3\.0' is not an integer"):
        seaforce.Scenario.from_dict({"sim.plant_substeps": 3.0})
    with pytest.raises(seaforce.ConfigError, match=r"sim\.plant_substeps = '3\.0' is not an integer"):
        seaforce.Scenario.from_yaml("sim:\n  plant_substeps: 3.0\n")
    # auto is text in Python, and accepted as text in both.
    assert seaforce.Scenario.from_yaml('controller:\n  lambda1: "auto"\n').controller.lambda1 == "auto"
    assert seaforce.Scenario.from_dict({"controller.lambda1": "auto"}).controller.lambda1 == "auto"


def test_a_derived_gain_out_of_range_names_what_it_was_derived_from():
    with pytest.raises(seaforce.ConfigError) as error:
        seaforce.Scenario.from_dict({"plant.motor_inertia": 1e-12})
    message = str(error.value)
    assert message.startswith("Scenario.from_dict: controller.lambda1 = 2039607.8054371139 is out of range")
    assert "controller.lambda1 was derived (auto)" in message
    assert "controller.nominal.motor_inertia = 1.0e-12 (follows plant.motor_inertia, from Scenario.from_dict)" in message


@pytest.mark.parametrize("content, says", [
    (b'name: "caf\xe9"\n', ":1: the byte 0xe9 at column 11 is not UTF-8"),
    (b"\x7fELF\x02\x01\x01\x00\x00\x00", ":1: a NUL byte at column 8: this is a binary file"),
])
def test_a_file_that_is_not_utf8_text_gives_a_config_error(tmp_path, content, says):
    file = tmp_path / "bad.yaml"
    file.write_bytes(content)
    with pytest.raises(seaforce.ConfigError) as error:
        seaforce.load_config(file)
    assert str(error.value).startswith(str(file) + says)


def test_a_config_path_that_is_no_regular_file_gives_a_config_error(tmp_path):
    fifo = tmp_path / "fifo.yaml"
    os.mkfifo(fifo)
    with pytest.raises(seaforce.ConfigError, match="it is a FIFO"):
        seaforce.load_config(fifo)
    with pytest.raises(seaforce.ConfigError, match="it is a character device"):
        seaforce.load_config("/dev/zero")


def test_a_message_quoting_bytes_that_are_not_utf8_still_arrives(tmp_path):
    # A file name in Latin-1: the message names it, with the byte escaped.
    name = os.fsdecode(b"caf\xe9.yaml")
    with pytest.raises(seaforce.ConfigError) as error:
        seaforce.load_config(tmp_path / name)
    assert "caf\\xe9.yaml: cannot read the configuration: No such file or directory" in str(error.value)


def test_every_declared_range_is_the_one_an_assignment_meets():
    # The range Python reads is the declaration's: one step outside an end is refused with a
    # message naming the field and that range.
    checked = 0
    for field in seaforce.scenario_fields():
        if field.range is None or field.kinds:
            continue
        for end, is_open, outward in ((field.range["lo"], field.range["lo_open"], -np.inf),
                                      (field.range["hi"], field.range["hi_open"], np.inf)):
            if not np.isfinite(end):
                continue
            if field.type == "integer":
                value = int(end) + (1 if outward > 0 else -1)
            else:
                value = end if is_open else float(np.nextafter(end, outward))
            scenario = seaforce.Scenario()
            section, name = field.path.rsplit(".", 1)
            with pytest.raises(seaforce.ConfigError) as error:
                setattr(getattr(scenario, section), name, value)
            assert str(error.value).startswith(field.path + " = "), str(error.value)
            assert "allowed " + field.allowed.replace(" or auto", "") in str(error.value)
            checked += 1
    assert checked > 60
    assert seaforce.scenario_fields()[2].range == {
        "lo": 0.0, "hi": 1e6, "lo_open": True, "hi_open": False}
