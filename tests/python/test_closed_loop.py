"""The paper's comparison through the two FMUs with fmpy: Table 2, h = 1 ms, 30 s."""

import pytest

import ftc_master as master
from reproduce import PAPER_TABLE2


@pytest.fixture(scope="module")
def rmse():
    return {case: {law: master.closed_loop(law=law, fault=fault).rmse() for law in master.LAWS}
            for case, fault in master.CASES.items()}


@pytest.mark.parametrize("case", [1, 2])
def test_every_rmse_within_25_percent_of_table_2(rmse, case):
    for law, paper in PAPER_TABLE2[case].items():
        for j in range(2):
            ratio = rmse[case][law][j] / paper[j]
            assert 0.75 <= ratio <= 1.25, f"case {case}, {law}, joint {j + 1}: {rmse[case][law][j]:.3e} vs {paper[j]:.3e}"


@pytest.mark.parametrize("case", [1, 2])
def test_ordering_and_the_compensators_gain(rmse, case):
    r = rmse[case]
    for j in range(2):
        assert r["CTC"][j] > 10 * r["CTC_ESO"][j], "CTC must be far worse than CTC-ESO"
        assert r["CTC_ESO"][j] > r["Proposed"][j]
        assert 2.2 <= r["CTC_ESO"][j] / r["Proposed"][j] <= 2.9
