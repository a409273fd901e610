"""The closed loop as an SSP 1.0 system (target/ssp/ArmLoop.ssp): the archive, its SSD and
parameter sets, and the loop run from it by fmpy's SSP master and by libcosim.

Both masters transfer connected values only after every component stepped (Jacobi): the torque
the plant applies over [t_k, t_k+1) was computed with q(t_k-1) held. fmpy's master starts with
zero torque over the first step, which is ftc_master's loop with delay=1 exactly; libcosim
passes the torque of initialisation over it. The case2_jacobi set's input_delay = 1 makes the
controller compensate the stale q.
"""

import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest

import packaged
from ftc import master, ssp

SSP = packaged.SSP
NS = ssp.NS
OMS_NS = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"
PRESETS = sorted(packaged.PRESETS)
SETS = ["case1", "case2", "case2_jacobi", *(f"preset_{p}" for p in PRESETS)]
CONNECTIONS = {
    ("plant", "q[1]", "controller", "q[1]"),
    ("plant", "q[2]", "controller", "q[2]"),
    ("controller", "tau[1]", "plant", "tau[1]"),
    ("controller", "tau[2]", "plant", "tau[2]"),
}


@pytest.fixture(scope="module", autouse=True)
def packaged_ssp():
    if not SSP.exists():
        pytest.fail(f"{SSP} missing: run `cargo run --release --bin package` first (scripts/test.sh does)")


@pytest.fixture(scope="module")
def reference():
    """ftc_master's loop (get q, set q, get tau, set tau, step), case 2 with the proposed law."""
    return master.closed_loop(law="Proposed", fault="abrupt")


@pytest.fixture(scope="module")
def fmpy_jacobi():
    return ssp.simulate(SSP, {**ssp.load_parameter_set(SSP, "case2_jacobi"), "controller.law": 3})


def ratio(measured, reference):
    return measured / reference


def within_one_percent(measured, reference) -> bool:
    """Table 2's case 2 RMSE (ftc_master's Gauss-Seidel loop) to within 1 % on both joints."""
    return bool(np.all(np.abs(ratio(measured, reference) - 1) < 0.01))


def test_archive_holds_both_fmus_the_ssd_and_every_parameter_set():
    with zipfile.ZipFile(SSP) as z:
        names = z.namelist()
        assert names[0] == "SystemStructure.ssd"
        for fmu in (packaged.CONTROLLER, packaged.PLANT):
            assert z.read(f"resources/{fmu.name}") == fmu.read_bytes(), "the FMUs package wrote"
        assert sorted(n for n in names if n.endswith(".ssv")) == sorted(f"resources/{s}.ssv" for s in SETS)
        # Reproducible: fixed timestamps, as in the FMUs.
        assert {i.date_time for i in z.infolist()} == {(1980, 1, 1, 0, 0, 0)}
    assert ssp.read_system(SSP).parameter_sets == sorted(SETS)


def test_ssd_describes_the_loop_and_its_experiment():
    with zipfile.ZipFile(SSP) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    assert root.tag == f"{{{NS['ssd']}}}SystemStructureDescription" and root.get("version") == "1.0"
    system = root.find("ssd:System", NS)
    components = {c.get("name"): c for c in system.iterfind("ssd:Elements/ssd:Component", NS)}
    assert {n: c.get("source") for n, c in components.items()} == {
        "controller": "resources/ArmController.fmu",
        "plant": "resources/ArmPlant.fmu",
    }
    connectors = {
        (n, k.get("name")): (k.get("kind"), [e.tag for e in k])
        for n, c in components.items()
        for k in c.iterfind("ssd:Connectors/ssd:Connector", NS)
    }
    connections = {
        (c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
        for c in system.iterfind("ssd:Connections/ssd:Connection", NS)
    }
    assert len(system.findall("ssd:Connections/ssd:Connection", NS)) == 4 and connections == CONNECTIONS
    real = [f"{{{NS['ssc']}}}Real"]
    for a, out, b, inp in connections:  # every connected variable has a typed connector (libcosim needs the type)
        assert connectors[(a, out)] == ("output", real) and connectors[(b, inp)] == ("input", real)
    # ArmLoop.ssp binds nothing (SSP 1.0 and OMSimulator would apply every binding): its run has the
    # models' start values; ArmLoop_<set>.ssp binds one set.
    assert root.find(".//ssd:ParameterBindings", NS) is None
    # OMSimulator imports a system only if its vendor annotation names the master; it must be the
    # system's last child (SSP 1.0's order).
    assert system[-1].tag == f"{{{NS['ssd']}}}Annotations"
    oms = system[-1].find("ssc:Annotation[@type='org.openmodelica']", NS)
    master_ = oms.find(f"{{{OMS_NS}}}Annotations/{{{OMS_NS}}}SimulationInformation/{{{OMS_NS}}}FixedStepMaster")
    assert master_.get("description") == "oms-ma" and float(master_.get("stepSize")) == 1e-3
    experiment = root.find("ssd:DefaultExperiment", NS)
    assert (float(experiment.get("startTime")), float(experiment.get("stopTime"))) == (0.0, 30.0)
    algorithm = experiment.find(
        "ssd:Annotations/ssc:Annotation[@type='com.opensimulationplatform']/osp:Algorithm/osp:FixedStepAlgorithm", NS
    )
    assert float(algorithm.get("baseStepSize")) == 1e-3
    system = ssp.read_system(SSP)
    assert (system.start_time, system.stop_time, system.step_size) == (0.0, 30.0, 1e-3)


def test_fmpy_reads_the_ssd_and_every_set_against_the_ssp_schemas():
    from fmpy.ssp.ssd import read_ssd, read_ssv

    ssd = read_ssd(str(SSP), validate=True)
    assert [c.name for c in ssd.system.elements] == ["controller", "plant"]
    for name in SETS:
        assert read_ssv(str(SSP), resource=f"resources/{name}.ssv", validate=True).name == name


def test_parameter_sets_are_typed_and_component_qualified():
    assert ssp.load_parameter_set(SSP, "case1") == {"plant.fault": 1}
    assert ssp.load_parameter_set(SSP, "case2") == {"plant.fault": 2}
    jacobi = ssp.load_parameter_set(SSP, "case2_jacobi")
    assert jacobi == {"plant.fault": 2, "controller.input_delay": 1}
    assert all(type(v) is int for v in jacobi.values())
    for preset in PRESETS:
        values = ssp.load_parameter_set(SSP, f"preset_{preset}")
        assert values == {f"controller.{k}": v for k, v in master.load_preset(preset).items()}, preset
        assert type(values["controller.law"]) is int and type(values["controller.tau_f"]) is float
    # Selectors are ssv:Integer in the files themselves.
    with zipfile.ZipFile(SSP) as z:
        root = ET.fromstring(z.read("resources/preset_balanced.ssv"))
    law = root.find("ssv:Parameters/ssv:Parameter[@name='controller.law']", NS)
    assert [e.tag for e in law] == [f"{{{NS['ssv']}}}Integer"]


def elements(root) -> list:
    """Every element of an XML tree as (tag, attributes but the description), in document order."""
    return [(e.tag, {k: v for k, v in e.attrib.items() if k != "description"}) for e in root.iter()]


@pytest.mark.parametrize("name", SETS)
def test_each_set_has_an_archive_binding_it_to_the_components_by_plain_names(name):
    path = ssp.archive(name)
    unbound = ssp.load_parameter_set(SSP, name)
    components = sorted({k.partition(".")[0] for k in unbound})
    with zipfile.ZipFile(path) as z, zipfile.ZipFile(SSP) as main:
        assert z.namelist()[0] == "SystemStructure.ssd"
        for fmu in (packaged.CONTROLLER, packaged.PLANT):
            assert z.read(f"resources/{fmu.name}") == fmu.read_bytes()
        sets = sorted(n for n in z.namelist() if n.endswith(".ssv"))
        assert sets == [f"resources/{name}/{c}.ssv" for c in components], "the set only, one file per component"
        root = ET.fromstring(z.read("SystemStructure.ssd"))
        assert {i.date_time for i in z.infolist()} == {(1980, 1, 1, 0, 0, 0)}
        # The same system: only the bindings (and the description) differ from ArmLoop.ssp's.
        for b in root.iterfind(".//ssd:ParameterBindings", NS):
            b.clear()
        plain = ET.fromstring(main.read("SystemStructure.ssd"))
        assert [t for t in elements(root) if not t[0].endswith("ParameterBindings")] == elements(plain)
        for c in components:
            ssv = ET.fromstring(z.read(f"resources/{name}/{c}.ssv"))
            # ecos selects the set by this name; the names are relative to the component.
            assert ssv.get("name") == name
            assert all("." not in p.get("name").partition("[")[0] for p in ssv.iterfind(".//ssv:Parameter", NS))
    system = ssp.read_system(path)
    assert system.parameter_sets == [] and system.bound_sets == [name]
    assert {c: [s for s, _ in b] for c, b in system.bindings.items()} == {
        c: [f"resources/{name}/{c}.ssv"] for c in components
    }
    assert ssp.bound_values(path) == unbound
    assert ssp.bound_values(SSP) == {}


def test_an_archive_no_set_binds_is_refused_naming_the_sets_that_have_one():
    with pytest.raises(ValueError, match=r"no SSP binds the parameter set 'case3'.*case1, case2, case2_jacobi"):
        ssp.archive("case3")


def test_fmpy_reads_every_per_set_archive_against_the_ssp_schemas():
    from fmpy.ssp.ssd import read_ssd

    for name in SETS:
        ssd = read_ssd(str(ssp.archive(name)), validate=True)  # reads and validates the bound .ssv files too
        bound = {c.name: [b.source for b in c.parameterBindings] for c in ssd.system.elements}
        assert all(sources in ([], [f"resources/{name}/{c}.ssv"]) for c, sources in bound.items()), bound


def test_fmpy_runs_a_per_set_archive_with_its_bound_set(fmpy_jacobi):
    # simulate_ssp ignores bindings: ssp.simulate hands it the bound values, so the per-set archive
    # gives the run of ArmLoop.ssp with the same set.
    bound = ssp.simulate(ssp.archive("case2_jacobi"))
    assert bound.dtype.names == fmpy_jacobi.dtype.names
    for n in bound.dtype.names:
        assert np.array_equal(bound[n], fmpy_jacobi[n]), n


def test_fmpy_ssp_master_is_jacobi_and_matches_ftc_master_with_a_one_sample_delay(fmpy_jacobi, reference):
    # fmpy's simulate_ssp sets each component's inputs, steps it, reads its outputs, and only
    # after all components applies the connections: a Jacobi master, which starts with zero torque.
    # That is ftc_master's loop with delay=1; with the same set both give the same trajectory.
    delayed = master.closed_loop(law="Proposed", fault="abrupt", delay=1, controller_values={"input_delay": 1})
    assert np.allclose(fmpy_jacobi["time"], delayed.t[1:], atol=1e-9)
    for i in (1, 2):
        assert np.max(np.abs(fmpy_jacobi[f"plant.q[{i}]"] - delayed.plant[f"q[{i}]"][1:])) < 1e-9
    fmpy, same, gauss_seidel = ssp.rmse(fmpy_jacobi), delayed.rmse(), reference.rmse()
    print(
        f"\nfmpy SSP case2_jacobi RMSE {fmpy}; ftc_master delay=1 input_delay=1 {same} "
        f"(ratio {ratio(fmpy, same)}); ftc_master case 2 {gauss_seidel} (ratio {ratio(fmpy, gauss_seidel)})"
    )
    assert np.allclose(fmpy, same, rtol=1e-6)
    # Compensated, the Jacobi loop tracks as well as the Gauss-Seidel one (measured: 1.0003).
    assert within_one_percent(fmpy, gauss_seidel)


def test_fmpy_ssp_without_the_delay_compensation_pays_for_the_jacobi_transfer(reference):
    fmpy = ssp.rmse(ssp.simulate(SSP, {**ssp.load_parameter_set(SSP, "case2"), "controller.law": 3}))
    print(f"\nfmpy SSP case2 (input_delay = 0) RMSE {fmpy}, ratio to ftc_master case 2 {ratio(fmpy, reference.rmse())}")
    assert np.all(np.isfinite(fmpy)) and np.all(fmpy < 1e-2)
    # Measured 30x and 17x: what input_delay = 1 is for.
    assert np.all(fmpy > 5 * reference.rmse())


def test_libcosim_runs_the_per_set_archive_with_the_set_it_binds(reference):
    # libcosim applies each component's first binding itself: the archive is the choice.
    outputs = ["plant.q[1]", "plant.q[2]", "controller.q_des[1]", "controller.q_des[2]", "plant.kappa[1]"]
    result = ssp.simulate_libcosim(ssp.archive("case2_jacobi"), output=outputs)
    # The set reached the plant: the abrupt fault sets in at 10 s.
    kappa = result["plant.kappa[1]"]
    assert np.all(kappa[result["time"] < 10 - 1e-9] == 0) and kappa[-1] > 0.99
    assert len(result) == 30000 and abs(result["time"][0] - 1e-3) < 1e-12 and abs(result["time"][-1] - 30.0) < 1e-9
    assert all(np.all(np.isfinite(result[n])) for n in result.dtype.names)
    libcosim, fmpy = ssp.rmse(result), reference.rmse()
    # ArmLoop.ssp's unbound set, applied through libcosim's API: input_delay = 0.
    uncompensated = ssp.rmse(ssp.simulate_libcosim(SSP, "case2"))
    print(
        f"\nlibcosim ArmLoop_case2_jacobi.ssp RMSE {libcosim}, ftc_master case 2 {fmpy}, "
        f"ratio {ratio(libcosim, fmpy)}; "
        f"ArmLoop.ssp + case2 (input_delay = 0): {uncompensated}, ratio {ratio(uncompensated, fmpy)}"
    )
    assert within_one_percent(libcosim, fmpy), "measured 1.0003"
    assert np.all(uncompensated > 5 * fmpy)


def test_the_main_archive_runs_as_it_is_with_the_start_values_or_a_named_set_in_fmpy_and_libcosim():
    # ArmLoop.ssp binds nothing: the default run has the models' start values (no fault); a named
    # set reaches the FMUs (fmpy: handed to simulate_ssp; libcosim: as initial values).
    out = ["plant.kappa[1]"]
    kappa = {
        (host.__name__, name): host(SSP, name, stop_time=10.5, output=out)["plant.kappa[1]"][-1]
        for host in (ssp.simulate, ssp.simulate_libcosim)
        for name in (None, "case2_jacobi")
    }
    assert all(k == 0 for (_, name), k in kappa.items() if name is None), kappa
    assert all(k > 0.3 for (_, name), k in kappa.items() if name is not None), kappa


@pytest.mark.parametrize("name", SETS)
def test_libcosim_applies_the_set_each_archive_binds(name):
    # Every value of the set, read back from the FMUs after one step of libcosim's own load.
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    path = ssp.archive(name)
    system = ssp.read_system(path)
    ex = CosimExecution.from_ssp_file(str(path))
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    assert ex.simulate_until(target_time=1_000_000)
    read = {"Real": observer.last_real_values, "Integer": observer.last_integer_values}
    for qualified, value in ssp.bound_values(path).items():
        element, _, variable = qualified.partition(".")
        v = system.components[element].variables[variable]
        slave = ex.slave_index_from_instance_name(element)
        assert read[v.type](slave, [v.valueReference]) == [value], qualified


def test_simulate_records_variables_without_a_connector():
    result = ssp.simulate(SSP, "case1", stop_time=0.05, output=["plant.q[1]", "controller.zeta_hat[1]"])
    assert result.dtype.names == ("time", "plant.q[1]", "controller.zeta_hat[1]")
    assert len(result) == 50 and np.all(np.isfinite(result["controller.zeta_hat[1]"]))
    assert np.any(result["controller.zeta_hat[1]"] != 0.0)


def crafted(tmp_path: Path, parameters: str) -> Path:
    """A copy of the SSP with resources/crafted.ssv holding `parameters`."""
    copy = tmp_path / "ArmLoop.ssp"
    with zipfile.ZipFile(SSP) as src, zipfile.ZipFile(copy, "w") as out:
        for info in src.infolist():
            out.writestr(info, src.read(info))
        out.writestr(
            "resources/crafted.ssv",
            f"""<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="{NS["ssv"]}" version="1.0" name="crafted">
  <ssv:Parameters>
    <ssv:Parameter name="plant.fault"><ssv:Integer value="2"/></ssv:Parameter>
    {parameters}
  </ssv:Parameters>
</ssv:ParameterSet>
""",
        )
    return copy


def test_a_set_naming_an_unknown_variable_is_refused_before_anything_runs(tmp_path, nothing_runs):
    copy = crafted(tmp_path, '<ssv:Parameter name="controller.no_such_gain"><ssv:Real value="1"/></ssv:Parameter>')
    pattern = r"parameter set 'crafted'.*'no_such_gain'.*'controller'"
    with pytest.raises(ValueError, match=pattern):
        ssp.load_parameter_set(copy, "crafted")
    with pytest.raises(ValueError, match=pattern):
        ssp.simulate(copy, "crafted")
    with pytest.raises(ValueError, match=pattern):
        ssp.simulate_libcosim(copy, "crafted")


@pytest.mark.parametrize(
    "parameter, message",
    [
        (
            '<ssv:Parameter name="robot.fault"><ssv:Integer value="1"/></ssv:Parameter>',
            "'robot.fault' names no component",
        ),
        ('<ssv:Parameter name="law"><ssv:Integer value="1"/></ssv:Parameter>', "'law' names no component"),
        (
            '<ssv:Parameter name="controller.law"><ssv:Real value="3"/></ssv:Parameter>',
            "'law' of component 'controller' is Integer",
        ),
        ('<ssv:Parameter name="controller.law"><ssv:Integer value="4"/></ssv:Parameter>', r"outside \[1, 3\]"),
        ('<ssv:Parameter name="controller.tau[1]"><ssv:Real value="1"/></ssv:Parameter>', "has causality output"),
    ],
)
def test_a_set_with_a_wrong_name_type_or_value_is_refused(tmp_path, nothing_runs, parameter, message):
    copy = crafted(tmp_path, parameter)
    with pytest.raises(ValueError, match=message):
        ssp.simulate(copy, "crafted")
