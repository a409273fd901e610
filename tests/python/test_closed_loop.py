"""The paper's comparison through the two FMUs with fmpy: Table 2, h = 1 ms, 30 s."""

import numpy as np
import pytest

import packaged
from ftc import master
from ftc.studies.reproduce import PAPER_TABLE2


@pytest.fixture(scope="module")
def rmse():
    return {
        case: {law: master.closed_loop(law=law, fault=fault).rmse() for law in packaged.LAWS}
        for case, fault in packaged.CASES.items()
    }


@pytest.mark.slow  # Table 2's six runs again (test_table2_unchanged.py holds them bit for bit in the fast tier)
@pytest.mark.parametrize("case", [1, 2])
def test_every_rmse_within_25_percent_of_table_2(rmse, case):
    for law, paper in PAPER_TABLE2[case].items():
        for j in range(2):
            ratio = rmse[case][law][j] / paper[j]
            assert 0.75 <= ratio <= 1.25, (
                f"case {case}, {law}, joint {j + 1}: {rmse[case][law][j]:.3e} vs {paper[j]:.3e}"
            )


@pytest.mark.slow  # the same six runs
@pytest.mark.parametrize("case", [1, 2])
def test_ordering_and_the_compensators_gain(rmse, case):
    r = rmse[case]
    for j in range(2):
        assert r["CTC"][j] > 10 * r["CTC_ESO"][j], "CTC must be far worse than CTC-ESO"
        assert r["CTC_ESO"][j] > r["Proposed"][j]
        assert 2.2 <= r["CTC_ESO"][j] / r["Proposed"][j] <= 2.9


@pytest.mark.parametrize("preset", [None, "balanced"])
def test_input_delay_compensates_a_one_sample_computation_delay(preset):
    """closed_loop(delay=1) applies the torque computed at t_k over [t_k+1, t_k+2); with
    input_delay = 1 the controller predicts over that sample (target: within 1.1x of the loop
    without delay)."""
    reference = master.closed_loop(law="Proposed", fault="abrupt", preset=preset).rmse()
    delayed = master.closed_loop(
        law="Proposed", fault="abrupt", preset=preset, delay=1, controller_values={"input_delay": 1}
    ).rmse()
    print(f"preset {preset}: delayed/undelayed RMSE {delayed / reference}")
    assert np.all(delayed <= 1.1 * reference)
