"""Beyond the paper: the plant's sensor and actuators, the controller's tuning, the presets."""

import numpy as np
import pytest
from fmpy import simulate_fmu

import arm_reference as arm
import packaged
from ftc import master
from ftc.master import Slave
from ftc.studies import tuning
from packaged import CONTROLLER as CONTROLLER_FMU
from packaged import PLANT as PLANT_FMU

N = 30_000


def plant_alone(values, stop=N * 1e-3):
    return simulate_fmu(
        str(PLANT_FMU),
        stop_time=stop,
        output_interval=1e-3,
        start_values=values,
        output=["q[1]", "q[2]", "q_true[1]", "q_true[2]"],
    )


def test_sensor_noise_has_the_set_statistics():
    r = plant_alone({"sensor.noise_std[1]": 1e-5, "sensor.noise_std[2]": 3e-5, "sensor.seed": 11})
    assert len(r) == N + 1
    for j, std in ((1, 1e-5), (2, 3e-5)):
        d = r[f"q[{j}]"] - r[f"q_true[{j}]"]
        assert abs(np.std(d) / std - 1) < 0.05, np.std(d)
        assert abs(np.mean(d)) <= 0.05 * std
    assert d[0] != 0.0, "t = 0 has its draw too"


def test_equal_seeds_repeat_and_different_seeds_differ():
    runs = [
        plant_alone({"sensor.noise_std[1]": 1e-4, "sensor.noise_std[2]": 1e-4, "sensor.seed": s}, stop=1.0)
        for s in (5, 5, 6)
    ]
    assert np.array_equal(runs[0]["q[1]"], runs[1]["q[1]"])
    assert not np.array_equal(runs[0]["q[1]"], runs[2]["q[1]"])
    assert np.array_equal(runs[0]["q_true[1]"], runs[2]["q_true[1]"]), "the noise does not touch the arm itself"


def test_quantised_readings_are_multiples_of_the_resolution():
    res = 2 * np.pi / 65536
    r = plant_alone(
        {"sensor.resolution[1]": res, "sensor.resolution[2]": 4 * res, "sensor.noise_std[1]": 1e-5}, stop=3.0
    )
    for j, step in ((1, res), (2, 4 * res)):
        k = r[f"q[{j}]"] / step
        assert np.allclose(k, np.round(k), rtol=0, atol=1e-6)
        assert np.all(np.abs(r[f"q[{j}]"] - r[f"q_true[{j}]"]) <= step / 2 + (5e-5 if j == 1 else 0) + 1e-12)


def _noisy_plant(name):
    return Slave(PLANT_FMU, name).initialise(
        {"fault": 2, "sensor.noise_std[1]": 1e-4, "sensor.noise_std[2]": 1e-4, "sensor.seed": 3}
    )


def _record(p, t0, steps):
    out = []
    for k in range(steps):
        q = p.fmu.getReal(p.vrs(["q[1]", "q[2]", "q_true[1]"]))
        out.append(q)
        p.fmu.setReal(p.vrs(["tau[1]", "tau[2]"]), list(arm.gravity(np.array(q[:2]))))
        p.fmu.doStep(currentCommunicationPoint=t0 + k * 1e-3, communicationStepSize=1e-3)
    return np.array(out)


def test_noise_replays_bit_exactly_after_a_state_restore():
    p = _noisy_plant("noisy")
    _record(p, 0.0, 500)
    state = p.fmu.getFMUstate()
    blob = p.fmu.serializeFMUstate(state)
    first = _record(p, 0.5, 500)
    p.fmu.setFMUstate(state)
    assert np.array_equal(_record(p, 0.5, 500), first)
    fresh = Slave(PLANT_FMU, "fresh")
    fresh.fmu.setFMUstate(fresh.fmu.deSerializeFMUstate(blob))
    assert np.array_equal(_record(fresh, 0.5, 500), first)
    p.fmu.freeFMUstate(state)
    for s in (p, fresh):
        s.free()


def test_the_plants_actuators_clip_the_torque():
    def after_one_step(values, tau):
        p = Slave(PLANT_FMU, "actuator").initialise(values)
        p.fmu.setReal(p.vrs(["tau[1]", "tau[2]"]), tau)
        p.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
        q = p.fmu.getReal(p.vrs(["q[1]", "q[2]"]))
        p.free()
        return q

    limited = {"actuator.saturate": True, "actuator.tau_max[1]": 30.0, "actuator.tau_max[2]": 10.0}
    assert after_one_step(limited, [500.0, -80.0]) == after_one_step({}, [30.0, -10.0])


def test_clipped_torque_never_exceeds_tau_max_and_tracking_recovers():
    limits = [80.0, 40.0]
    free = master.closed_loop("Proposed", "abrupt")
    r = master.closed_loop(
        "Proposed", "abrupt", controller_values={"saturate": True, "tau_max[1]": limits[0], "tau_max[2]": limits[1]}
    )
    tau = np.stack([r.controller["tau[1]"], r.controller["tau[2]"]])
    assert np.all(np.abs(tau) <= np.array(limits)[:, None])
    saturated = np.any(np.abs(tau) >= np.array(limits)[:, None], axis=0)
    assert saturated[:100].sum() >= 10, "the start must saturate for this test to mean anything"
    assert not saturated[1000:].any()
    assert np.all(r.rmse() <= 1.05 * free.rmse()), (r.rmse(), free.rmse())


def test_calculated_parameters_show_the_gains_in_effect():
    c = Slave(CONTROLLER_FMU, "gains")
    c.fmu.setupExperiment(startTime=0.0)
    c.fmu.enterInitializationMode()
    names = ["eso_gain[1]", "eso_gain[2]", "eso_gain[3]", "kp_used", "kv_used"]
    assert np.allclose(c.fmu.getReal(c.vrs(names)), [800, 2.8e5, 7e6, 500, 200])
    c.set({"observer_form": 2, "omega_o": 150.0, "gain_form": 2, "omega_c": 70.0})
    assert np.allclose(c.fmu.getReal(c.vrs(names)), [450, 3 * 150**2, 150**3, 4900, 140])
    c.free()


def test_the_ramp_starts_at_the_measured_q_and_joins_the_paper_trajectory():
    r = master.closed_loop(
        "Proposed",
        "none",
        stop_time=2.0,
        controller_values={"ramp_time": 1.0},
        plant_values={"q0[1]": -0.4, "q0[2]": 0.3},
    )
    assert (r.controller["q_des[1]"][0], r.controller["q_des[2]"][0]) == (-0.4, 0.3)
    late = r.t >= 1.0
    xd = np.array([arm.desired(t)[0] for t in r.t[late]])
    assert np.allclose(r.controller["q_des[1]"][late], xd[:, 0], atol=1e-12)
    # No kilo-newton-metre kick: the start is at rest on the arm's own position.
    assert np.abs(r.controller["tau[1]"][:50]).max() < 100


def test_the_low_pass_advances_once_per_step_however_often_tau_is_read():
    c = Slave(CONTROLLER_FMU, "lpf").initialise({"tau_f": 0.02})
    taus = []
    for k in range(5):
        c.fmu.setReal(c.vrs(["q[1]", "q[2]"]), [1e-4 * (k + 1), 0.0])
        first = c.fmu.getReal(c.vrs(["tau[1]"]))
        assert c.fmu.getReal(c.vrs(["tau[1]"])) == first
        taus.append(first[0])
        c.fmu.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
    c.free()
    assert len(set(taus)) == 5


@pytest.fixture(scope="module")
def paper_reference():
    return tuning.mean_over_seeds("paper", "Proposed")


@pytest.mark.slow  # a study over many runs of 30 s (scripts/test.sh runs it; `-m "not slow"` skips it)
@pytest.mark.parametrize("preset", list(tuning.ACCEPTANCE))
def test_presets_meet_their_accuracy_and_noise_targets(preset, paper_reference):
    rmse, noise = tuning.mean_over_seeds(preset, "Proposed")
    r_max, n_max = tuning.ACCEPTANCE[preset]
    assert rmse / paper_reference[0] <= r_max, rmse / paper_reference[0]
    assert noise / paper_reference[1] <= n_max, noise / paper_reference[1]


@pytest.mark.slow  # a study over many runs of 30 s (scripts/test.sh runs it; `-m "not slow"` skips it)
@pytest.mark.parametrize("preset", packaged.PRESETS)
def test_no_preset_diverges_under_payload_or_delay(preset):
    for plant, delay in (({**tuning.noisy(1), "m2": 1.95}, 0), (tuning.noisy(1), 1)):
        rmse, noise = tuning.run(preset, "Proposed", plant, delay)
        assert np.isfinite(rmse) and rmse < 1e-2 and np.isfinite(noise), (plant, delay, rmse)
