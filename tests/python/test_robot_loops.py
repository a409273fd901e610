"""The paper's controller on the UR5 and the Panda in closed loop through fmpy (ftc.studies.robots),
in shorter runs than results/robots.md (6 s, the abrupt fault on joints 2 and 3 from 2 s):
every law tracks fault-free; under the fault the RMSE orders CTC >> CTC-ESO > proposed as in the
paper's Table 2; a 30 % unmodelled payload, with the default gains and with the balanced preset,
stays bounded."""

import numpy as np
import pytest

from ftc.studies import robots

pytestmark = pytest.mark.slow  # the robots study in short: 26 loops of 6 s on 6 and 7 joints

STOP, FAULT = 6.0, 2.0


@pytest.fixture(scope="module")
def abrupt(robot_fmus):
    return {
        (key, law): robots.rmse(robots.run(robot_fmus[key], law, "abrupt", STOP, FAULT), FAULT)
        for key in ("ur5", "panda")
        for law in ("CTC", "CTC_ESO", "Proposed")
    }


@pytest.mark.parametrize("key", ["ur5", "panda"])
def test_every_law_tracks_without_a_fault(robot_fmus, key):
    for law in ("CTC", "CTC_ESO", "Proposed"):
        r = robots.run(robot_fmus[key], law, "fault-free", 3.0, FAULT)
        assert robots.bounded(r, 0.05), (key, law)
        assert robots.rmse(r, 1.0) < 5e-3, (key, law, robots.rmse(r, 1.0))


@pytest.mark.parametrize("key", ["ur5", "panda"])
def test_under_the_abrupt_fault_ctc_is_far_worse_than_ctc_eso_worse_than_proposed(abrupt, key):
    ctc, eso, proposed = (abrupt[(key, law)] for law in ("CTC", "CTC_ESO", "Proposed"))
    print(f"{key}: RMSE after the fault CTC {ctc:.3e}, CTC-ESO {eso:.3e}, proposed {proposed:.3e} rad")
    assert ctc > 5 * eso, (ctc, eso)
    assert eso > proposed, (eso, proposed)


@pytest.mark.parametrize("key", ["ur5", "panda"])
@pytest.mark.parametrize("case", ["payload", "payload+balanced"])
def test_an_unmodelled_payload_does_not_make_the_loop_diverge(robot_fmus, key, case):
    r = robots.run(robot_fmus[key], "Proposed", case, STOP, FAULT)
    assert robots.bounded(r, 0.1), (key, case)
    assert np.isfinite(robots.rmse(r)) and robots.rmse(r, 1.0) < 0.02, (key, case, robots.rmse(r, 1.0))
