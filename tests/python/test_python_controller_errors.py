"""A controller written in Python that returns the wrong thing is told which method, what it
returned and what was expected."""

import numpy as np
import pytest

import seaforce


@pytest.fixture
def short_scenario():
    s = seaforce.Scenario()
    s.human.release_time = 0.05
    s.sim.duration = 0.1
    return s


class ReturnsText:
    def update(self, measured):
        return "0.1"


class ReturnsNothing:
    def update(self, measured):
        pass


class ReturnsAFlag:
    def update(self, measured):
        return True


class ReturnsATuple:
    def update(self, measured):
        return (0.1, 0.0)


@pytest.mark.parametrize("controller, returned", [
    (ReturnsText(), r"'0\.1' \(str\)"),
    (ReturnsNothing(), r"None \(NoneType\)"),
    (ReturnsAFlag(), r"True \(bool\)"),
    (ReturnsATuple(), r"\(0\.1, 0\.0\) \(tuple\)"),
])
def test_a_wrong_return_type_names_the_method_and_the_expected_type(short_scenario, controller,
                                                                     returned):
    name = type(controller).__qualname__
    with pytest.raises(TypeError, match=rf"^{name}\.update\(\) returned {returned}: expected a "
                                        r"seaforce\.ControllerOutput or a torque in Nm \(float\)"):
        seaforce.simulate(short_scenario, controller)


def test_a_missing_return_is_pointed_out(short_scenario):
    with pytest.raises(TypeError, match="is a return statement missing"):
        seaforce.simulate(short_scenario, ReturnsNothing())


def test_numbers_of_every_kind_are_torques_but_a_bool_is_not(short_scenario):
    class ReturnsNumpy:
        def update(self, measured):
            return np.float32(0.0)

    class ReturnsInt:
        def update(self, measured):
            return 0

    for controller in (ReturnsNumpy(), ReturnsInt()):
        result = seaforce.simulate(short_scenario, controller)
        assert max(abs(result["tau_m"])) == 0.0
    # True would be a torque of 1 Nm.
    with pytest.raises(TypeError, match=r"ReturnsAFlag\.update\(\) returned True \(bool\)"):
        seaforce.simulate(short_scenario, ReturnsAFlag())
