"""With every sensor, actuator and tuning parameter at its default, the paper's runs are the ones
recorded before those features existed (golden/table2_runs.json, recorded at commit 3da0492),
bit for bit: the RMSEs and a hash of every sample of q and tau."""

import hashlib
import json
from pathlib import Path

import numpy as np
import pytest

import packaged
from ftc import master

GOLDEN = json.loads((Path(__file__).parent / "golden" / "table2_runs.json").read_text())


@pytest.mark.parametrize("case, law", [(c, law) for c in packaged.CASES for law in packaged.LAWS])
def test_default_run_is_bit_identical_to_the_recorded_one(case, law):
    r = master.closed_loop(law=law, fault=packaged.CASES[case])
    series = np.stack([r.plant["q[1]"], r.plant["q[2]"], r.controller["tau[1]"], r.controller["tau[2]"]])
    golden = GOLDEN[f"case{case}_{law}"]
    assert [float(x) for x in r.rmse()] == golden["rmse"]
    assert hashlib.sha256(series.astype("<f8").tobytes()).hexdigest() == golden["sha256_q_tau"]
