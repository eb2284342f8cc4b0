"""The C ABI (include/seaforce/c/seaforce_control.h) through ctypes alone: libseaforce_control.so
configured from a controller section in YAML gives, for the same inputs, bit for bit the tau_m of
the pybind module's C++ IntegralSlidingModeController configured from a scenario holding that
section; a bad field comes back as the loader's field-named message in the error buffer."""

import ctypes
import glob
import math
import os
import random
import struct

import pytest

import seaforce

DT = 1.0 / 3000.0
SECTION = "kind: ilar\nswitching_gain: 0.4\nboundary_layer: 15\nresonator:\n  gain: 0.3\n"
INPUT_FIELDS = ["tau_d", "tau_d_dot", "tau_d_ddot", "theta_m", "theta_h", "omega_m", "omega_h",
                "alpha_h"]


class SfInput(ctypes.Structure):
    _fields_ = [(name, ctypes.c_double) for name in INPUT_FIELDS]


class SfOutput(ctypes.Structure):
    _fields_ = [("tau_m", ctypes.c_double), ("w", ctypes.c_double), ("tau_r", ctypes.c_double),
                ("status", ctypes.c_uint16)]


def storage_size():
    """SF_CONTROLLER_STORAGE_SIZE, read from the header rather than copied."""
    header = os.path.join(os.environ.get("SEAFORCE_SOURCE_DIR", "."), "include", "seaforce", "c",
                          "seaforce_control.h")
    with open(header) as f:
        for line in f:
            if line.startswith("#define SF_CONTROLLER_STORAGE_SIZE"):
                return int(line.split()[2])
    raise AssertionError("SF_CONTROLLER_STORAGE_SIZE not found in " + header)


class SfController(ctypes.Structure):
    _fields_ = [("storage", ctypes.c_double * (storage_size() // 8))]


def library_path():
    path = os.environ.get("SEAFORCE_CONTROL_LIBRARY")
    if path:
        return path
    build = os.environ.get("SEAFORCE_BUILD_DIR", os.path.join(os.getcwd(), "build"))
    found = glob.glob(os.path.join(build, "**", "libseaforce_control.so"), recursive=True)
    if not found:
        pytest.skip("libseaforce_control.so is not built")
    return found[0]


@pytest.fixture(scope="module")
def lib():
    lib = ctypes.CDLL(library_path())
    lib.sf_abi_version.restype = ctypes.c_uint32
    lib.sf_controller_configure.argtypes = [ctypes.POINTER(SfController), ctypes.c_char_p,
                                            ctypes.c_double, ctypes.c_char_p, ctypes.c_size_t]
    lib.sf_controller_configure.restype = ctypes.c_int
    lib.sf_controller_update.argtypes = [ctypes.POINTER(SfController), ctypes.POINTER(SfInput),
                                         ctypes.POINTER(SfOutput)]
    lib.sf_controller_update.restype = ctypes.c_int
    lib.sf_controller_period.argtypes = [ctypes.POINTER(SfController)]
    lib.sf_controller_period.restype = ctypes.c_double
    return lib


def configure(lib, section, dt=DT):
    controller = SfController()
    error = ctypes.create_string_buffer(512)
    status = lib.sf_controller_configure(ctypes.byref(controller), section.encode(), dt, error,
                                         len(error))
    return controller, status, error.value.decode()


def inputs(n, seed=5):
    rng = random.Random(seed)
    w = 2 * math.pi * 4.0
    for i in range(n):
        t = i * DT
        theta_h = rng.uniform(-0.2, 0.2)
        yield {"tau_d": 0.8 * math.sin(w * t), "tau_d_dot": 0.8 * w * math.cos(w * t),
               "tau_d_ddot": -0.8 * w * w * math.sin(w * t), "theta_h": theta_h,
               "theta_m": theta_h + 0.7 * math.sin(w * t) + rng.uniform(-2e-3, 2e-3),
               "omega_m": rng.uniform(-3, 3), "omega_h": rng.uniform(-3, 3),
               "alpha_h": rng.uniform(-50, 50)}


def bits(x):
    return struct.pack("<d", x)


def test_the_library_is_the_abi_of_the_header(lib):
    with open(os.path.join(os.environ.get("SEAFORCE_SOURCE_DIR", "."),
                           "include/seaforce/c/seaforce_control.h")) as f:
        version = next(int(line.split()[2]) for line in f if line.startswith("#define SF_ABI_VERSION"))
    assert lib.sf_abi_version() == version


def test_ilar_through_ctypes_is_bit_identical_to_the_cpp_law(lib):
    controller, status, error = configure(lib, SECTION)
    assert status == 0, error
    assert lib.sf_controller_period(ctypes.byref(controller)) == DT
    indented = "".join("  " + line + "\n" for line in SECTION.splitlines())
    scenario = seaforce.Scenario.from_yaml("controller:\n" + indented)
    cpp = seaforce.IntegralSlidingModeController.from_config(scenario, DT)
    assert cpp.parameters.resonator.gain == 0.3
    out = SfOutput()
    compared = 0
    for values in inputs(3000):
        c_in = SfInput(**values)
        assert lib.sf_controller_update(ctypes.byref(controller), ctypes.byref(c_in),
                                        ctypes.byref(out)) == 0
        expected = cpp.update(seaforce.ControllerInput(**values))
        assert bits(out.tau_m) == bits(expected.tau_m), (compared, out.tau_m, expected.tau_m)
        assert bits(out.w) == bits(expected.w), compared
        compared += 1
    assert compared == 3000


def test_a_bad_field_is_named_in_the_error_buffer_and_leaves_zero_torque(lib):
    controller, status, error = configure(lib, "kind: ilar\nswitching_gain: 400\n")
    assert status == 6  # SF_ERROR_INVALID_CONFIG
    assert error.startswith("controller_yaml:2: controller.switching_gain = 400 is out of range"), error
    out = SfOutput()
    lib.sf_controller_update(ctypes.byref(controller), ctypes.byref(SfInput(tau_d=1.0)),
                             ctypes.byref(out))
    assert out.tau_m == 0.0 and out.status & 0x8000  # SF_STATUS_NOT_INITIALISED
    _, status, error = configure(lib, "kind: ilar\nswitching_gian: 0.4\n")
    assert status == 6 and "switching_gain" in error, error
    _, status, error = configure(lib, SECTION, dt=0.0)
    assert status == 6 and error.startswith("control_period = 0"), error


def test_a_short_error_buffer_is_cut_and_terminated(lib):
    controller = SfController()
    error = ctypes.create_string_buffer(b"x" * 16)
    status = lib.sf_controller_configure(ctypes.byref(controller), b"kind: nope\n", DT, error, 8)
    assert status == 6
    assert error.raw[:8] == b"control\0"  # 7 characters of the message, then the NUL
    assert error.raw[8:] == b"x" * 8 + b"\0"  # nothing written past error_size
