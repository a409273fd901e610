"""Stick-slip through the robot plant FMUs, with the Coulomb friction and damping their URDFs give
(xarm7: F_c = 1 N.m and 2 to 10 N.m.s/rad on every joint; z1: 1 to 2 of each). The torque is
gravity from pinocchio (which the FMUs match to 1e-10) plus an offset per joint:

- below F_c on every joint, the arm stays exactly at rest, step after step (not a bit of creep,
  not one velocity of either sign: no chattering at the communication step);
- above F_c on one joint, the joints move as the stick-slip problem of the URDF's M(q) says (found
  here by enumerating every joint's stick / slide-forwards / slide-backwards);
- a joint set moving against its friction comes to rest inside a step and stays there;
- where the stops fall does not depend on the communication step: 1 ms and 20 ms steps agree.

The plant's own unit tests (src/core/integrator.rs) check the one-joint case against its analytic
solution."""

import itertools

import numpy as np
import pinocchio
import pytest
from scipy.linalg import expm

from ftc.master import Slave
from ftc.studies import robots
from test_robot_plant_oracle import DAMPED_ARMS, start_value

H = 1e-3


@pytest.fixture(scope="module")
def arms(robot_fmus):
    missing = [a for a in DAMPED_ARMS.values() if not a.plant.exists()]
    if missing:
        pytest.fail("not packaged: run " + " and ".join(f"`{robots.packaging_command(a)}`" for a in missing))
    return DAMPED_ARMS


class Plant:
    """One plant FMU instance at q0 (q̇0 optional), stepped with a held torque."""

    def __init__(self, arm, qdot0=None):
        self.arm, self.n = arm, arm.n
        n = self.n
        values = {"fault": 0, **{f"q0[{i}]": q for i, q in enumerate(arm.q0, 1)}}
        if qdot0 is not None:
            values.update({f"qdot0[{i}]": v for i, v in enumerate(qdot0, 1)})
        self.slave = Slave(arm.plant, "friction").initialise(values)
        self.vr_tau = self.slave.vrs([f"tau[{i}]" for i in range(1, n + 1)])
        self.vr_out = self.slave.vrs(
            [f"q_true[{i}]" for i in range(1, n + 1)] + [f"qdot[{i}]" for i in range(1, n + 1)]
        )
        self.t = 0.0

    def state(self):
        y = np.array(self.slave.fmu.getReal(self.vr_out))
        return y[: self.n], y[self.n :]

    def step(self, tau, h=H):
        self.slave.fmu.setReal(self.vr_tau, [float(x) for x in tau])
        self.slave.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        self.t += h
        return self.state()

    def free(self):
        self.slave.free()


def dynamics(arm):
    model = arm.pinocchio_model()
    data = model.createData()
    q0 = np.array(arm.q0)
    m = pinocchio.crba(model, data, q0)
    m = np.triu(m) + np.triu(m, 1).T
    return model, data, q0, m, pinocchio.computeGeneralizedGravity(model, data, q0).copy()


def coulomb(arm):
    return np.array([start_value(arm, f"friction.coulomb[{i}]") for i in range(1, arm.n + 1)])


def stick_slip_modes(m, load, fc):
    """The one consistent assignment of stick (0) / slide (+1, -1) at rest under `load` (every
    torque but friction): q̈ = 0 with |f| <= F_c where stuck, f = -s F_c with s q̈ > 0 where
    sliding, M q̈ = load + f."""
    n = len(load)
    found = []
    for signs in itertools.product((0, 1, -1), repeat=n):
        s = np.array(signs, dtype=float)
        free = s != 0
        a = np.zeros(n)
        rhs = load - fc * s
        if free.any():
            a[free] = np.linalg.solve(m[np.ix_(free, free)], rhs[free])
        f = m @ a - rhs
        if np.all(np.abs(f[~free]) <= fc[~free]) and np.all(s[free] * a[free] > 0):
            found.append((s, a))
    assert len(found) == 1, found
    return found[0]


@pytest.mark.parametrize("key", ["xarm7", "z1"])
def test_a_torque_below_the_friction_holds_the_arm_exactly_at_rest(arms, key):
    arm = arms[key]
    _, _, q0, _, gravity = dynamics(arm)
    fc = coulomb(arm)
    assert np.all(fc > 0)
    plant = Plant(arm)
    try:
        for k in range(300):
            # Alternating offsets of 95 % of F_c: a chattering plant would creep or flip signs.
            offset = 0.95 * fc * (1 if k % 2 else -1) * np.where(np.arange(arm.n) % 2, 1, -1)
            q, qdot = plant.step(gravity + offset)
            assert np.array_equal(qdot, np.zeros(arm.n)), (k, qdot)
            assert np.array_equal(q, q0), (k, q - q0)
    finally:
        plant.free()


@pytest.mark.parametrize("key", ["xarm7", "z1"])
@pytest.mark.parametrize("joint", [1, 3])
def test_above_the_friction_the_joints_break_away_as_the_stick_slip_problem_says(arms, key, joint):
    arm = arms[key]
    _, _, q0, m, gravity = dynamics(arm)
    fc = coulomb(arm)
    offset = 0.3 * fc
    offset[joint] = 1.6 * fc[joint]
    signs, a = stick_slip_modes(m, offset, fc)
    assert signs[joint] == 1
    plant = Plant(arm)
    try:
        dt = 1e-5  # short against the damping's time constants (~1e-4 s on the wrists)
        q, qdot = plant.step(gravity + offset, dt)
    finally:
        plant.free()
    held = signs == 0
    assert np.array_equal(qdot[held], np.zeros(held.sum())) and np.array_equal(q[held], q0[held])
    moving = ~held
    # Over dt the moving joints' damping acts as q̇ = A⁻¹ (1 − e^{−A dt}) q̈(0), A = M_FF⁻¹ D_F
    # (M, gravity and C q̇ change by less than 1e-6 over dt).
    damping = np.array([start_value(arm, f"friction.viscous[{i}]") for i in range(1, arm.n + 1)])
    a_flow = np.linalg.solve(m[np.ix_(moving, moving)], np.diag(damping[moving]))
    expected = np.linalg.solve(a_flow, (np.eye(moving.sum()) - expm(-a_flow * dt)) @ a[moving])
    print(f"{arm.name}, joint {joint + 1} pushed: moving {np.flatnonzero(moving) + 1}, q̇ {qdot[moving]} vs {expected}")
    assert np.allclose(qdot[moving], expected, rtol=1e-5)
    assert np.all(np.sign(qdot[moving]) == signs[moving])


@pytest.mark.parametrize("key", ["xarm7", "z1"])
def test_a_moving_joint_comes_to_rest_inside_a_step_and_stays(arms, key):
    arm = arms[key]
    _, _, q0, _, gravity = dynamics(arm)
    joint = 2
    qdot0 = np.zeros(arm.n)
    qdot0[joint] = 0.05
    plant = Plant(arm, qdot0)
    try:
        history = [plant.step(gravity) for _ in range(200)]
    finally:
        plant.free()
    v = np.array([qdot for _, qdot in history])
    stopped = np.flatnonzero(np.all(v == 0.0, axis=1))
    assert stopped.size, "the arm comes to rest"
    first = stopped[0]
    print(f"{arm.name}: at rest from step {first + 1} on")
    assert np.array_equal(stopped, np.arange(first, len(history))), "and stays there"
    assert np.all(v[:, joint] >= 0.0), "the pushed joint never moves backwards"
    q_final = history[-1][0]
    assert np.array_equal(q_final, history[first][0])


@pytest.mark.parametrize("key", ["xarm7", "z1"])
def test_stick_slip_does_not_depend_on_the_communication_step(arms, key):
    arm = arms[key]
    _, _, _, _, gravity = dynamics(arm)
    fc = coulomb(arm)
    # Joints 1 and 2 driven past their friction and back, through stops and breakaways.

    def drive(t):
        return gravity + fc * np.where(np.arange(arm.n) < 2, 1.5 * np.sin(2 * np.pi * t / 0.4), 0.5)

    runs = []
    for h in (1e-3, 20e-3):
        plant = Plant(arm)
        try:
            samples = []
            for k in range(int(round(0.4 / 20e-3))):
                tau = drive(k * 20e-3)
                for _ in range(int(round(20e-3 / h))):
                    q, qdot = plant.step(tau, h)
                samples.append(np.concatenate([q, qdot]))
        finally:
            plant.free()
        runs.append(np.array(samples))
    fine, coarse = runs
    driven = fine[:, arm.n : arm.n + 2]
    at_rest = np.mean(driven == 0.0)
    print(
        f"{arm.name}: driven joints' largest |q̇| {np.max(np.abs(driven)):.3f} rad/s, at rest in {at_rest:.0%} of them"
    )
    assert np.max(np.abs(driven)) > 1e-2 and np.any(driven == 0.0), "the driven joints slid and stuck"
    difference = np.max(np.abs(fine - coarse))
    print(f"{arm.name}: 1 ms and 20 ms steps differ by {difference:.2e} (q, q̇) over 0.4 s")
    assert difference <= 1e-9
