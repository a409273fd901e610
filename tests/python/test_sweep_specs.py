"""Sweep specs refused before any run, as `FILE: KEY: why` with exit status 2: unknown names,
wrong types, empty ranges (the first round), and hostile input (issue 18): run counts beyond
the cap, NaN and infinities in any value, range, step or draw, Integers beyond Int32 or a
variable's declared range, draws that repeat or leave the range, runs too long to be bounded.
Each message names the key, the value, what is allowed and what to do; stderr holds that one
line and nothing else. The checks count runs without making them: `--check` answers at once."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

import packaged
from ftc.sweep import cli
from ftc.sweep.keys import SpecError
from ftc.sweep.limits import MAX_RUNS
from ftc.sweep.runs import Expansion
from ftc.sweep.spec import load_spec

SWEEP = [sys.executable, "-m", "ftc.sweep"]
GOOD = '[fixed]\n"plant.fault" = 2\n[grid]\n"controller.law" = ["CTC", "Proposed"]\n'
RANDOM = """
name = "ids"
[fixed]
"plant.fault" = "abrupt"
"plant.sensor.noise_std[1]" = 1e-5
[grid]
"controller.law" = ["CTC", "CTC_ESO", "Proposed"]
[random]
count = 5
seed = 7
"plant.m2" = { uniform = [1.3, 1.95] }
"plant.abrupt.Tf[1]" = { uniform = [5.0, 15.0] }
"plant.sensor.seed" = { integers = [1, 1000000] }
"""


def spec_file(tmp_path, text, name="spec.toml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def refused(tmp_path, text: str | None, *args, env: dict | None = None, path: Path | None = None) -> str:
    """Runs the command on the spec (`text` written to spec.toml, or the file at `path`); asserts
    exit status 2, one line on stderr, nothing written; returns `KEY: why` (the line without
    `error: FILE: `). `env`: variables set for the command (FTC_FMU_DIR, say)."""
    path = path or spec_file(tmp_path, text)
    out = tmp_path / "out"
    r = subprocess.run(
        [*SWEEP, str(path), "--out", str(out), *args],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
        env={**os.environ, **(env or {})},
    )
    assert r.returncode == 2, r.stdout + r.stderr
    assert r.stdout == "" and r.stderr.count("\n") == 1, r.stderr
    prefix = f"error: {path}: "
    assert r.stderr.startswith(prefix), r.stderr
    assert not out.exists(), "nothing may be written before the spec is good"
    return r.stderr[len(prefix) :].rstrip("\n")


# ------------------------------------------------------------------------------------------------
# The first round: names, types, empty ranges
# ------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text, key, why",
    [
        (
            '[grid]\n"plant.m3" = [1.0, 2.0]\n',
            'grid."plant.m3"',
            "unknown variable: ArmClosedLoop.fmu has no parameter 'plant.m3' (close: plant.m2",
        ),
        ("[fixed]\nm2 = 1.5\n", "fixed.m2", "parameters are named controller.<name> or plant.<name>"),
        ('[fixed]\n"plant.m2" = "heavy"\n', 'fixed."plant.m2"', "plant.m2 is a Real; 'heavy' is a string"),
        (
            '[fixed]\n"plant.fault" = 2.0\n',
            'fixed."plant.fault"',
            "plant.fault is an Integer or one of the names none, incipient, abrupt; 2.0 is a Real",
        ),
        ('[fixed]\n"controller.law" = "PID"\n', 'fixed."controller.law"', "'PID' is not a controller.law name"),
        (
            '[fixed]\n"controller.saturate" = 1\n',
            'fixed."controller.saturate"',
            "is a Boolean (true or false); 1 is an Integer",
        ),
        ('[grid]\n"plant.m2" = [1.3, "x"]\n', 'grid."plant.m2"[1]', "plant.m2 is a Real; 'x' is a string"),
        ('[grid]\n"plant.m2" = []\n', 'grid."plant.m2"', "the list has no values"),
        (
            '[grid]\n"plant.m2" = { start = 2.0, stop = 1.0, step = 0.1 }\n',
            'grid."plant.m2"',
            "the range has no values: from 2.0 to 1.0 by 0.1",
        ),
        (
            '[grid]\n"plant.m2" = { start = 1.0, stop = 2.0, num = 0 }\n',
            'grid."plant.m2"',
            "the range has no values (num = 0)",
        ),
        (
            '[random]\ncount = 0\n"plant.m2" = { uniform = [1.3, 2.0] }\n',
            "random.count",
            "the run count must be positive, got 0",
        ),
        (
            '[random]\ncount = -5\n"plant.m2" = { uniform = [1.3, 2.0] }\n',
            "random.count",
            "the run count must be positive, got -5",
        ),
        (
            '[random]\ncount = 2.5\n"plant.m2" = { uniform = [1.3, 2.0] }\n',
            "random.count",
            "the run count is an Integer; 2.5 is a Real",
        ),
        ('[random]\n"plant.m2" = { uniform = [1.3, 2.0] }\n', "random.count", "random draws need a run count"),
        (
            '[random]\ncount = 3\n"plant.sensor.seed" = { uniform = [1, 9] }\n',
            'random."plant.sensor.seed"',
            "uniform draws Reals; plant.sensor.seed is an Integer",
        ),
        ('[fixed]\n"plant.q[1]" = 0.1\n', 'fixed."plant.q[1]"', "plant.q[1] is an output, not a parameter"),
        ('[fixed]\n"master.delay" = 1\n', 'fixed."master.delay"', 'it needs fmu = "two_fmus"'),
        ("stop_tme = 3.0\n", "stop_tme", "unknown key"),
        (
            'fmu = "two_fmus"\nstep = 0.01\n',
            "step",
            "metrics from the samples need a sample at every tick: step = 0.001 s",
        ),
        ('[fixed]\npreset = "loud"\n', "fixed.preset", "no preset 'loud'"),
        ("[grid\n", "", "not valid TOML"),
    ],
)
def test_a_bad_spec_names_the_file_the_key_and_why(tmp_path, text, key, why):
    path = spec_file(tmp_path, text)
    with pytest.raises(SpecError) as e:
        load_spec(path)
    assert e.value.file == str(path)
    assert e.value.key == key, str(e.value)
    assert why in e.value.why, str(e.value)


def test_the_command_exits_non_zero_on_a_bad_spec_before_any_run(tmp_path):
    path = spec_file(tmp_path, GOOD + '"plant.m2" = { start = 2.0, stop = 1.0 }\n')
    out = tmp_path / "out"
    r = subprocess.run([*SWEEP, str(path), "--out", str(out)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2
    assert r.stderr.strip() == f'error: {path}: grid."plant.m2": the range has no values: from 2.0 to 1.0 by 1'
    assert not out.exists(), "nothing may be written before the spec is good"


def test_run_ids_are_stable_and_follow_the_parameters(tmp_path):
    text = RANDOM
    a, b = load_spec(spec_file(tmp_path, text)), load_spec(spec_file(tmp_path, text, "again.toml"))
    assert [r.run_id for r in a.runs] == [r.run_id for r in b.runs]
    assert len({r.run_id for r in a.runs}) == len(a.runs) == 15
    more = load_spec(spec_file(tmp_path, text.replace("count = 5", "count = 8"), "more.toml"))
    assert {r.run_id for r in a.runs} < {r.run_id for r in more.runs}, "a larger count keeps the earlier draws"
    noisier = text.replace('"plant.sensor.noise_std[1]" = 1e-5', '"plant.sensor.noise_std[1]" = 2e-5')
    other = load_spec(spec_file(tmp_path, noisier, "o.toml"))
    assert not {r.run_id for r in a.runs} & {r.run_id for r in other.runs}


# ------------------------------------------------------------------------------------------------
# Hostile input (issue 18), each input of the issue on its own: exit status 2 and the message
# ------------------------------------------------------------------------------------------------

CAP = "a sweep takes at most 10^6 runs (grids and draws together)"
M2 = "plant.m2 takes finite Reals >= 0"


def test_a_range_of_10_to_the_12_values_is_refused_by_the_cap(tmp_path):
    text = '[grid]\n"plant.m2" = { start = 1.0, stop = 2.0, num = 1000000000000 }\n'
    assert refused(tmp_path, text) == f'grid."plant.m2".num: num = 10^12 values, but {CAP}: lower num'


def test_a_count_of_10_to_the_12_draws_is_refused_by_the_cap(tmp_path):
    text = '[random]\ncount = 1000000000000\n"plant.m2" = { uniform = [1.3, 2.0] }\n'
    assert refused(tmp_path, text) == f"random.count: count = 10^12 draws, but {CAP}: lower count"


def test_a_1000_cubed_grid_is_refused_by_the_cap_before_any_value_is_made(tmp_path):
    axes = "".join(f'"plant.{n}" = {{ start = 1, stop = 1000 }}\n' for n in ("m1", "m2", "l1"))
    assert refused(tmp_path, "[grid]\n" + axes) == (
        "grid: plant.m1 (1000 values) x plant.m2 (1000 values) x plant.l1 (1000 values) = 10^9 runs, but a sweep "
        "takes at most 10^6: fewer values or draws, or several sweeps"
    )


def test_check_of_a_spec_of_3_million_runs_is_refused_by_the_cap(tmp_path):
    text = '[grid]\n"plant.m1" = { start = 1, stop = 3000 }\n"plant.m2" = { start = 1, stop = 1000 }\n'
    assert refused(tmp_path, text, "--check") == (
        "grid: plant.m1 (3000 values) x plant.m2 (1000 values) = 3000000 runs, but a sweep takes at most 10^6: "
        "fewer values or draws, or several sweeps"
    )


def test_check_counts_a_spec_at_the_cap_without_making_its_runs(tmp_path, monkeypatch, capsys):
    text = '[grid]\n"plant.m1" = { start = 1, stop = 1000 }\n"plant.m2" = { start = 1, stop = 1000 }\n'
    path = spec_file(tmp_path, text)

    def no_runs(self):
        raise AssertionError("--check made the runs")

    monkeypatch.setattr(Expansion, "runs", no_runs)
    assert cli.main([str(path), "--check"]) == 0
    assert capsys.readouterr().out.startswith(f"{path}: {MAX_RUNS} runs in 1 scenario(s)")


def test_a_range_starting_at_nan_is_refused(tmp_path):
    text = '[grid]\n"plant.m2" = { start = nan, stop = 2.0, step = 0.1 }\n'
    assert refused(tmp_path, text) == (
        f'grid."plant.m2".start: plant.m2 = nan is not a finite number; {M2}: give one of those'
    )


def test_a_range_stopping_at_inf_is_refused(tmp_path):
    text = '[grid]\n"plant.m2" = { start = 1.0, stop = inf, step = 0.1 }\n'
    assert (
        refused(tmp_path, text)
        == f'grid."plant.m2".stop: plant.m2 = inf is not a finite number; {M2}: give one of those'
    )


def test_a_range_with_a_nan_step_is_refused(tmp_path):
    text = '[grid]\n"plant.m2" = { start = 1.0, stop = 2.0, step = nan }\n'
    assert refused(tmp_path, text) == (
        'grid."plant.m2".step: step = nan is not a step plant.m2 can take: give a finite non-zero Real'
    )


def test_a_uniform_draw_up_to_inf_is_refused(tmp_path):
    text = '[random]\ncount = 3\n"plant.m2" = { uniform = [0, inf] }\n'
    assert refused(tmp_path, text) == (
        'random."plant.m2".uniform: uniform = [0, inf]: inf is not a finite number; give low and high as finite '
        f"numbers ({M2})"
    )


def test_a_normal_draw_with_an_infinite_std_is_refused(tmp_path):
    text = '[random]\ncount = 3\n"plant.m2" = { normal = [1, inf] }\n'
    assert refused(tmp_path, text) == (
        'random."plant.m2".normal: normal = [1, inf]: inf is not a finite number; give the mean and the std as '
        f"finite numbers ({M2})"
    )


def test_a_nan_stop_time_is_refused(tmp_path):
    assert refused(tmp_path, "stop_time = nan\n" + GOOD) == (
        "stop_time: stop_time = nan is not a finite number: give a positive number (s)"
    )


def test_a_seed_beyond_int32_is_refused_and_int32s_largest_is_taken(tmp_path):
    text = '[fixed]\n"plant.sensor.seed" = 9223372036854775807\n'
    assert refused(tmp_path, text) == (
        'fixed."plant.sensor.seed": plant.sensor.seed = 9223372036854775807 does not fit an FMI 2.0 Integer (32 bits); '
        "plant.sensor.seed takes Integers in [-2147483648, 2147483647]: give one of those"
    )
    spec = load_spec(spec_file(tmp_path, text.replace("9223372036854775807", "2147483647"), "largest.toml"))
    assert [r.settings["plant.sensor.seed"] for r in spec.runs] == [2147483647], "the row records what the FMU gets"


# ------------------------------------------------------------------------------------------------
# Hostile input beyond the list: the same rules wherever a value can come from
# ------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text, expected",
    [
        (  # an Integer outside the range its FMU declares (modelDescription.xml, read by fmpy)
            '[fixed]\n"controller.law" = 7\n',
            'fixed."controller.law": controller.law = 7 is outside controller.law\'s declared range, Integers in '
            "[1, 3]: give a value in that range",
        ),
        (  # a Real outside its declared range, in a list
            '[grid]\n"controller.epsilon" = [0.01, 1.5]\n',
            'grid."controller.epsilon"[1]: controller.epsilon = 1.5 is outside controller.epsilon\'s declared range, '
            "Reals in [0, 1]: give a value in that range",
        ),
        (  # Integer draws beyond Int32
            '[random]\ncount = 3\n"plant.sensor.seed" = { integers = [1, 4294967296] }\n',
            'random."plant.sensor.seed".integers: high = 4294967296 does not fit an FMI 2.0 Integer (32 bits); '
            "plant.sensor.seed takes Integers in [-2147483648, 2147483647]: give one of those",
        ),
        (  # normal draws leave the declared range
            '[random]\ncount = 1000\n"controller.omega_c" = { normal = [1.0, 5.0] }\n',
            'random."controller.omega_c".normal: 413 of the 1000 draws are outside what controller.omega_c takes '
            "(finite Reals >= 0), the first (draw 2) -0.092897: narrow the distribution",
        ),
        (  # draws that repeat make the same run twice
            '[random]\ncount = 10\n"plant.sensor.seed" = { integers = [1, 3] }\n',
            "random: draws 1 and 7 of the 10 are the same (plant.sensor.seed = 1), and 7 draws repeat an earlier "
            "one: each would be a run twice; widen the ranges or lower count",
        ),
        (  # a step below the values' resolution
            '[grid]\n"plant.m2" = { start = 1.0, stop = 1.0000000000000004, step = 1e-17 }\n',
            'grid."plant.m2": the values repeat: [0] and [1] are both 1.0 (the step is below the values\' '
            "resolution); give a larger step or fewer values",
        ),
        (  # a span beyond the doubles
            '[grid]\n"plant.m2" = { start = 0.0, stop = 1.7e308, step = 1e-300 }\n',
            'grid."plant.m2": from 0.0 to 1.7e+308 by 1e-300 is more than 10^6 values, but a sweep takes at most 10^6 '
            "runs (grids and draws together): a larger step",
        ),
        (  # scenarios together beyond the cap
            '[[scenario]]\nname = "a"\ngrid = { "plant.m1" = { start = 1, stop = 600 }, "plant.m2" = { start = 1, '
            'stop = 1000 } }\n[[scenario]]\nname = "b"\ngrid = { "plant.m1" = { start = 1, stop = 600 }, '
            '"plant.m2" = { start = 1, stop = 1000 } }\n',
            "scenario[1]: the scenarios up to 'b' make 1200000 runs, but a sweep takes at most 10^6: fewer values "
            "or draws, or several sweeps",
        ),
        (  # a run that would never end
            "stop_time = 1e300\n",
            "stop_time: stop_time = 1e+300 s in steps of 1000 s is 1e+297 communication steps a run; a run takes "
            "at most 10^7: a shorter stop_time or a longer step",
        ),
        (  # a delay longer than the run
            'fmu = "two_fmus"\nstop_time = 1.0\n[fixed]\n"master.delay" = 5000\n',
            'fixed."master.delay": master.delay = 5000 samples is more than the 1000 steps of a run: give a delay '
            "in [0, stop_time / step]",
        ),
        (
            "[monitor]\nrecovery_bound = inf\n",
            "monitor.recovery_bound: monitor.recovery_bound = inf is not a finite number: give a positive number (rad)",
        ),
        ("scenario = [1, 2]\n", "scenario[0]: a scenario is a table ([[scenario]] ...), not an Integer"),
        ("monitor = 3\n", "monitor: monitor is a table: start = ..., recovery_bound = ..., divergence_bound = ..."),
    ],
)
def test_hostile_values_anywhere_are_refused_with_the_key_the_value_and_the_range(tmp_path, text, expected):
    assert refused(tmp_path, text) == expected


def test_a_preset_file_that_is_not_a_parameter_set_or_holds_nan_is_refused(tmp_path):
    (tmp_path / "garbage.ssv").write_text("not xml")
    message = refused(tmp_path, '[fixed]\npreset = "garbage.ssv"\n')
    assert message.startswith(f"fixed.preset: {tmp_path / 'garbage.ssv'} is not a parameter set of ArmController.fmu")
    ssv = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    (tmp_path / "nan.ssv").write_text(
        f'<?xml version="1.0"?><ssv:ParameterSet xmlns:ssv="{ssv}" version="1.0" name="x"><ssv:Parameters>'
        '<ssv:Parameter name="kp"><ssv:Real value="nan"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>'
    )
    assert refused(tmp_path, '[grid]\npreset = ["paper", "nan.ssv"]\n') == (
        f"grid.preset: the preset {tmp_path / 'nan.ssv'} sets controller.kp = nan is not a finite number; "
        "controller.kp takes finite Reals >= 0: give one of those"
    )


# ------------------------------------------------------------------------------------------------
# Hostile input, round 3 (issue 23, item 12): every input keeps the promise, one line and exit 2
# ------------------------------------------------------------------------------------------------


def test_a_robot_name_too_long_for_a_file_name_is_one_line_at_robot(tmp_path):
    why = refused(tmp_path, f'robot = "{"A" * 5000}"\n', "--check")
    assert why.startswith("robot: a robot name of 5000 characters makes FMU file names longer than the 255"), why
    assert "at most 241 characters" in why, why


def test_a_truncated_robot_fmu_is_one_line_at_robot_with_the_command_that_packages_it_again(tmp_path):
    fmus = tmp_path / "fmu"
    fmus.mkdir()
    data = (packaged.FMU_DIR / "UR5ClosedLoop.fmu").read_bytes()
    (fmus / "UR5ClosedLoop.fmu").write_bytes(data[: len(data) // 3])
    for role in ("Controller", "Plant"):
        shutil.copy(packaged.FMU_DIR / f"UR5{role}.fmu", fmus)
    why = refused(tmp_path, 'robot = "UR5"\n', env={"FTC_FMU_DIR": str(fmus)})
    assert why.startswith(f"robot: {fmus / 'UR5ClosedLoop.fmu'}: the FMU is not a zip archive"), why
    assert why.endswith(
        "package it again with `cargo run --release --bin package -- --urdf FILE --name UR5` (FILE: its URDF)"
    )


def test_a_paper_fmu_that_is_no_fmu_is_one_line_at_fmu(tmp_path):
    fmus = tmp_path / "fmu"
    fmus.mkdir()
    (fmus / "ArmClosedLoop.fmu").write_bytes(b"PK\x03\x04 torn")
    why = refused(tmp_path, GOOD, env={"FTC_FMU_DIR": str(fmus)})
    assert why.startswith(f"fmu: {fmus / 'ArmClosedLoop.fmu'}: the FMU is not a zip archive"), why
    assert why.endswith("package it again with `cargo run --release --bin package`"), why


def test_an_fmu_holding_a_member_that_escapes_is_one_line(tmp_path):
    fmus = tmp_path / "fmu"
    fmus.mkdir()
    with zipfile.ZipFile(packaged.CLOSED_LOOP) as src, zipfile.ZipFile(fmus / "ArmClosedLoop.fmu", "w") as out:
        for info in src.infolist():
            out.writestr(info, src.read(info))
        out.writestr("../../../escaped", b"x")
    why = refused(tmp_path, GOOD, env={"FTC_FMU_DIR": str(fmus)})
    assert why.startswith("fmu: ") and "member '../../../escaped' is refused" in why, why


def test_a_spec_that_is_a_fifo_is_one_line_at_once(tmp_path):
    fifo = tmp_path / "spec.toml"
    os.mkfifo(fifo)
    assert refused(tmp_path, None, "--check", path=fifo) == "the spec is not a regular file"


def test_a_spec_that_is_not_utf8_is_one_line(tmp_path):
    path = tmp_path / "latin1.toml"
    path.write_bytes('description = "Regelgüte"\n'.encode("latin-1"))
    assert refused(tmp_path, None, "--check", path=path) == "the spec is not UTF-8 text (byte 21): TOML is UTF-8"


def test_a_spec_beyond_the_size_cap_is_one_line_without_being_read(tmp_path):
    path = tmp_path / "huge.toml"
    with path.open("wb") as f:
        f.truncate((64 << 20) + 1)  # sparse: nothing to read, the size alone refuses it
    why = refused(tmp_path, None, "--check", path=path)
    assert why == f"the spec has {(64 << 20) + 1} bytes, more than the 64 MiB a spec takes", why
