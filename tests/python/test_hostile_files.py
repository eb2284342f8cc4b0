"""What the Python API does with hostile inputs: a FIFO, a device, a binary file, a trace too
large for the memory, a metric window that is NaN or reversed. Each is refused with a ValueError
(seaforce.ConfigError is one) naming the file or the window and why, never a hang, a MemoryError
without a message or a UnicodeDecodeError. Calls that used to hang run in a child process with a
timeout, so that a regression fails instead of hanging the suite."""

import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import seaforce


def _run_child(code, timeout=20):
    """Runs code in a fresh interpreter that imports seaforce like this one; returns the result."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], env=env,
                          capture_output=True, text=True, timeout=timeout)


@pytest.mark.parametrize("loader", ["load_trace", "load_sweep"])
def test_a_device_or_a_fifo_is_refused_by_its_kind(tmp_path, loader):
    fifo = tmp_path / "fifo.csv"
    os.mkfifo(fifo)
    for path, kind in (("/dev/zero", "a character device"), (str(fifo), "a FIFO")):
        child = _run_child(f"""
            import seaforce
            try:
                seaforce.{loader}({path!r})
            except ValueError as error:
                print(error)
            """)
        assert child.returncode == 0, child.stderr
        assert f"{path}: cannot read" in child.stdout and kind in child.stdout, child.stdout


@pytest.mark.parametrize("loader", [seaforce.load_trace, seaforce.load_sweep])
def test_a_binary_file_is_refused_with_the_offset_of_the_first_bad_byte(tmp_path, loader):
    binary = tmp_path / "sweep.csv"
    binary.write_bytes(b"controller,\xff\xfe\x00garbage")
    with pytest.raises(ValueError, match=r"sweep.csv: cannot read .*: a NUL byte at offset 13"):
        loader(binary)
    latin1 = tmp_path / "latin1.csv"
    latin1.write_bytes("t,tau_d\n0,1\n# caf\xe9\n".encode("latin-1"))
    with pytest.raises(ValueError, match=r"the byte 0xe9 at offset 17 is not UTF-8"):
        loader(latin1)


# AddressSanitizer reserves terabytes of address space: a sanitized module cannot run under
# RLIMIT_AS. The normal build runs these tests.
_under_asan = pytest.mark.skipif("asan" in os.environ.get("LD_PRELOAD", ""),
                                 reason="AddressSanitizer cannot run under RLIMIT_AS")


@_under_asan
def test_simulate_refuses_a_trace_larger_than_the_address_space_limit():
    # 2000 s at 3 kHz: a 652 MiB trace, refused under a 600 MB address space whatever the machine.
    child = _run_child("""
        import resource
        import seaforce
        resource.setrlimit(resource.RLIMIT_AS, (600 * 1000 * 1024, resource.RLIM_INFINITY))
        s = seaforce.Scenario()
        s.update({"sim.duration": 2000})
        try:
            seaforce.simulate(s)
        except seaforce.ConfigError as error:
            print(error)
        """)
    assert child.returncode == 0, child.stderr
    assert "the simulation needs 652 MiB for its trace" in child.stdout, child.stdout
    assert "of memory available" in child.stdout


@_under_asan
def test_load_trace_refuses_a_file_larger_than_the_address_space_limit(tmp_path):
    big = tmp_path / "big.csv"
    with open(big, "wb") as f:
        f.truncate(900 * 1000 * 1024)  # sparse: no disk used
    child = _run_child(f"""
        import resource
        import seaforce
        resource.setrlimit(resource.RLIMIT_AS, (600 * 1000 * 1024, resource.RLIM_INFINITY))
        try:
            seaforce.load_trace({str(big)!r})
        except ValueError as error:
            print(error)
        """)
    assert child.returncode == 0, child.stderr
    assert "big.csv: cannot read a trace: it is 878 MiB, more than the" in child.stdout, \
        child.stdout


@pytest.mark.parametrize("window, why", [((np.nan, 1.0), "is not a number"),
                                         ((0.0, np.nan), "is not a number"),
                                         ((0.4, 0.1), "is reversed")])
def test_a_metric_window_that_is_nan_or_reversed_is_refused(short_scenario, window, why):
    r = seaforce.simulate(short_scenario)
    for call in (lambda: seaforce.error_summary(r["t"], r["tau_d"], r["tau_s"], window),
                 lambda: seaforce.periodic_error_statistics(r["t"], r["tau_d"], r["tau_s"], 4.0,
                                                            window),
                 lambda: seaforce.control_effort(r["t"], r["tau_m"], window)):
        with pytest.raises(seaforce.ConfigError, match=f"the time window .* s {why}"):
            call()
