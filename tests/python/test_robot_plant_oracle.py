"""The robot plant FMUs against pinocchio's forward dynamics (ABA), each side under the same
PD + gravity law tau = G(q) + Kp (q_d - q) - Kd qdot, computed in Python with pinocchio from the
side's own state at every 1 ms step and held over it:

- UR5Plant and PandaPlant with friction 0 (fault 0) over 5 s against ABA integrated by scipy's
  DOP853 (rtol = atol = 1e-12);
- Xarm7Plant, Z1Plant, UR5Plant and PandaPlant with their URDF's <dynamics damping> (xarm7: 2 to
  10 N.m.s/rad on links down to 1.4e-4 kg.m2, h D / m up to 15 at 1 ms, where RK4 diverges within
  milliseconds; z1: 1 to 2; UR5: none; Panda: 0.003) and Coulomb friction 0 (the FMUs'
  friction.coulomb[i]) over 1 s against ABA under tau - D qdot integrated by scipy's Radau
  (rtol = 1e-10, atol = 1e-12).

Each side closes its own loop: fed the FMU's torques open loop, the oracle would drift off like an
unstabilised arm under gravity (a 1e-13 difference grows as exp(sqrt(g/l) t), to 0.08 rad on the UR5
and tens of radians on the Panda in 5 s), which measures the arm's instability, not the plant.

The gains are diagonal, Kp_i = w^2 M_ii(q0) and Kd_i = 2 zeta w M_ii(q0) with w = 10 rad/s and
zeta = 0.7: a well-damped motion of a few tenths of a radian on every joint, slow enough against
1 ms for RK4 to be accurate (a uniform Kp would make the light wrist joints stiff)."""

import numpy as np
import pinocchio
import pytest
from fmpy import read_model_description
from scipy.integrate import solve_ivp

from ftc.master import Slave
from ftc.studies import robots

pytestmark = pytest.mark.slow  # an oracle over seconds of simulation (`-m "not slow"` skips it)

H = 1e-3
W, ZETA = 10.0, 0.7

# The damped arms of issue 17 as `ftc.studies.robots` describes arms (packaged with the
# defaults: `package --urdf FILE --name NAME`; scripts/test.sh packages them).
DAMPED_ARMS = {
    "xarm7": robots.Arm(
        "Xarm7", "xarm_description/urdf/xarm7.urdf", None, (), (0.0, 0.3, 0.0, 0.8, 0.0, 0.5, 0.0), 0.3, 4.0
    ),
    "z1": robots.Arm("Z1", "z1_description/urdf/z1.urdf", None, (), (0.0, 1.0, -1.0, 0.3, 0.2, 0.0, -0.5), 0.3, 4.0),
}


@pytest.fixture(scope="session")
def arms(robot_fmus):
    missing = [a for a in DAMPED_ARMS.values() if not a.plant.exists()]
    if missing:
        pytest.fail("not packaged: run " + " and ".join(f"`{robots.packaging_command(a)}`" for a in missing))
    return {**robot_fmus, **DAMPED_ARMS}


def oracle_step(model, data, x, tau, n, damping, method, tol):
    def f(_, y):
        q = pinocchio.integrate(model, pinocchio.neutral(model), y[:n])
        return np.concatenate([y[n:], pinocchio.aba(model, data, q, y[n:], tau - damping * y[n:])])

    sol = solve_ivp(f, (0.0, H), x, method=method, **tol)
    assert sol.success
    return sol.y[:, -1]


def start_value(arm, name):
    variable = next(v for v in read_model_description(str(arm.plant)).modelVariables if v.name == name)
    return float(variable.start)


def track(arm, stop, damped, method, tol):
    """max |q_FMU - q_pinocchio| over [0, stop] and the largest motion, with the FMU's friction
    as packaged (its URDF's damping) when `damped`, else with friction 0."""
    n = arm.n
    model = arm.pinocchio_model()
    data = model.createData()
    q0 = np.array(arm.q0)

    def config(q):
        return pinocchio.integrate(model, pinocchio.neutral(model), q)

    m0 = np.diag(pinocchio.crba(model, data, config(q0)))
    kp, kd = W * W * m0, 2 * ZETA * W * m0
    q_d = q0 + 0.3 * np.cos(np.arange(n))
    values = {"fault": 0, **{f"q0[{i}]": q for i, q in enumerate(q0, 1)}}
    values.update({f"friction.coulomb[{i}]": 0.0 for i in range(1, n + 1)})
    if damped:
        # The FMU keeps the damping it was packaged with: the URDF's, as pinocchio reads it.
        damping = np.array([start_value(arm, f"friction.viscous[{i}]") for i in range(1, n + 1)])
        assert np.array_equal(damping, np.array(model.damping)), (damping, model.damping)
    else:
        damping = np.zeros(n)
        values.update({f"friction.viscous[{i}]": 0.0 for i in range(1, n + 1)})
    s = Slave(arm.plant, "oracle").initialise(values)
    try:
        vr_tau = s.vrs([f"tau[{i}]" for i in range(1, n + 1)])
        vr_out = s.vrs([f"q_true[{i}]" for i in range(1, n + 1)] + [f"qdot[{i}]" for i in range(1, n + 1)])
        x = np.concatenate([q0, np.zeros(n)])
        worst, moved = 0.0, 0.0

        def law(q, qdot):
            return pinocchio.computeGeneralizedGravity(model, data, config(q)) + kp * (q_d - q) - kd * qdot

        for k in range(int(round(stop / H))):
            y = np.array(s.fmu.getReal(vr_out))
            worst = max(worst, float(np.max(np.abs(y[:n] - x[:n]))))
            moved = max(moved, float(np.max(np.abs(y[:n] - q0))))
            s.fmu.setReal(vr_tau, list(law(y[:n], y[n:])))
            s.fmu.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
            x = oracle_step(model, data, x, law(x[:n], x[n:]), n, damping, method, tol)
        y = np.array(s.fmu.getReal(vr_out))
        worst = max(worst, float(np.max(np.abs(y[:n] - x[:n]))))
    finally:
        s.free()
    print(
        f"{arm.name}: max |q_FMU - q_pinocchio| = {worst:.3e} rad over {stop} s (motion up to {moved:.3f} rad, "
        f"damping up to {damping.max():g} N.m.s/rad)"
    )
    return worst, moved


@pytest.mark.parametrize("key", ["ur5", "panda"])
def test_the_plant_fmu_follows_pinocchios_forward_dynamics(arms, key):
    worst, moved = track(arms[key], 5.0, False, "DOP853", {"rtol": 1e-12, "atol": 1e-12})
    assert moved > 0.2
    assert worst <= 1e-8


@pytest.mark.parametrize("key", ["xarm7", "z1", "ur5", "panda"])
def test_the_plant_fmu_with_its_urdf_damping_follows_pinocchio_by_radau(arms, key):
    worst, moved = track(arms[key], 1.0, True, "Radau", {"rtol": 1e-10, "atol": 1e-12})
    assert moved > 0.1
    assert worst <= 1e-7
