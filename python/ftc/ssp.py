"""The closed loop as an SSP 1.0 system, written by `cargo run --release --bin package`
(src/bin/package/ssp.rs) to target/ssp/ (ftc.paths.ssp_dir()):

- ArmLoop.ssp: SystemStructure.ssd (the components `controller` and `plant`, the connections
  plant.q[i] -> controller.q[i] and controller.tau[i] -> plant.tau[i], the default experiment
  0-30 s with OSP's fixed-step annotation of 1 ms, OMSimulator's annotation naming its fixed-step
  master), both FMUs under resources/, and every parameter set unbound as resources/<name>.ssv
  with component-qualified names (`plant.fault`, `controller.law`): case1, case2, case2_jacobi and
  preset_<name> per controller preset. Run as it is, the system has the models' start values.
- ArmLoop_<set>.ssp, one per set: the same system with that set bound to the components
  (resources/<set>/<component>.ssv, plain names, the ssv:ParameterSet named after the set).

Each master chooses a set its own way, and so does each function here:

    simulate(SSP, "case2_jacobi")               # fmpy: the set handed to simulate_ssp (it ignores bindings)
    simulate(archive("case2_jacobi"))           # fmpy: the archive's bound set, handed over the same way
    simulate_libcosim(archive("case2_jacobi"))  # libcosim applies the bound set itself
    simulate_ecos(archive("case2_jacobi"))      # ecos: init(parameter_set="case2_jacobi")
    rmse(result)                                # q - q_des per joint over t >= 3 s

(OMSimulator, which is not on PyPI, applies every binding: `OMSimulator --stopTime=30
ArmLoop_case2.ssp`.) A set is checked against the FMUs before anything runs (`load_parameter_set`:
an unknown variable, a wrong type or an out-of-range value is a ValueError naming the set, the
variable and the component). Before that the archive itself is checked whole, its components'
FMUs included (ftc.archive.check_ssp: member names, links, sizes, sources inside the archive, no
nested SSP), and read with fmpy's read_ssd and read_ssv; nothing is unpacked from one that fails.
The SSP defaults to ArmLoop.ssp of ftc.paths.ssp_dir() (FTC_SSP_DIR); a robot's <NAME>Loop.ssp
runs alike, with its joint count.

fmpy's SSP master, libcosim and ecos hand over connected values only after every component has
stepped (Jacobi): the torque the plant applies over [t_k, t_k+1) was computed from q(t_k-1).
`case2_jacobi` sets the controller's input_delay = 1, which compensates that; OMSimulator's
master is Gauss-Seidel and runs `case2`.
"""

from __future__ import annotations

import shutil
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ftc import paths
from ftc.archive import check_ssp, member_model_description

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}
SSD = "SystemStructure.ssd"
SETS_DIR = "resources/"

NANOS = 1_000_000_000


def archive(parameter_set: str, robot: str = paths.ARM) -> Path:
    """<FTC_SSP_DIR>/<robot>Loop_<set>.ssp (default the paper's ArmLoop_<set>.ssp): the system with
    that set bound (ValueError if there is none)."""
    path = paths.ssp(robot, parameter_set)
    if not path.exists():
        prefix = f"{robot}Loop_"
        written = sorted(p.stem.removeprefix(prefix) for p in path.parent.glob(f"{prefix}*.ssp"))
        raise ValueError(
            f"no SSP binds the parameter set {parameter_set!r}: {path} does not exist (the sets with one: "
            f"{', '.join(written) or 'none; run `cargo run --release --bin package`'})"
        )
    return path


@dataclass
class Component:
    name: str
    source: str  # the FMU's path inside the archive
    model: object  # fmpy's ModelDescription of that FMU
    connectors: dict = field(default_factory=dict)  # connector name -> kind

    @property
    def variables(self) -> dict:
        return {v.name: v for v in self.model.modelVariables}


@dataclass
class System:
    """What SystemStructure.ssd says, with the components' model descriptions."""

    name: str
    components: dict  # name -> Component
    connections: list  # (start element, start connector, end element, end connector)
    start_time: float
    stop_time: float | None
    step_size: float | None  # the osp:FixedStepAlgorithm baseStepSize of the default experiment
    parameter_sets: list  # the names of resources/*.ssv (unbound, component-qualified names)
    bindings: dict = field(default_factory=dict)  # component -> [(source, set name)], in the SSD's order

    @property
    def bound_sets(self) -> list:
        """The names of the sets bound to components, sorted."""
        return sorted({name for bound in self.bindings.values() for _, name in bound})

    @property
    def joints(self) -> int:
        """The joint count of the loop: the plant's outputs q[1], q[2], ... in a row (0 without a plant)."""
        plant = self.components.get("plant")
        variables = plant.variables if plant else {}
        n = 0
        while (v := variables.get(f"q[{n + 1}]")) is not None and v.causality == "output":
            n += 1
        return n


def _default_experiment(ssd: bytes) -> tuple:
    """(start, stop, step) of the SSD's DefaultExperiment as text (None where absent): fmpy's
    read_ssd reads neither it nor OSP's fixed-step annotation."""
    from lxml import etree

    root = etree.fromstring(ssd, etree.XMLParser(resolve_entities=False, no_network=True))
    experiment = root.find("ssd:DefaultExperiment", NS)
    if experiment is None:
        return None, None, None
    fixed = experiment.find("ssd:Annotations/ssc:Annotation/osp:Algorithm/osp:FixedStepAlgorithm", NS)
    return experiment.get("startTime"), experiment.get("stopTime"), None if fixed is None else fixed.get("baseStepSize")


def _number(ssp: Path, what: str, text: str | None) -> float | None:
    if text is None:
        return None
    try:
        value = float(text)
    except ValueError:
        raise ValueError(f"{ssp.name}: the default experiment's {what} {text!r} is not a number") from None
    if not np.isfinite(value):
        raise ValueError(f"{ssp.name}: the default experiment's {what} {text!r} is not finite")
    return value


def read_system(ssp: Path | str | None = None) -> System:
    """The system of an SSP (default: ArmLoop.ssp in ftc.paths.ssp_dir()): checked whole first,
    its components' FMUs included (ftc.archive.check_ssp, which reads SystemStructure.ssd with
    fmpy's read_ssd), then the model descriptions of its FMUs read from inside the archive."""
    ssp = Path(ssp or paths.ssp())
    checked = check_ssp(ssp)
    sources = {c.name: c for c in checked.components}
    components, bindings = {}, {}
    for element in checked.ssd.system.elements:
        if element.name not in sources:
            continue  # a signal dictionary reference: no component
        c = sources[element.name]
        model = member_model_description(checked, c)
        connectors = {k.name: k.kind for k in element.connectors}
        components[c.name] = Component(c.name, c.source, model, connectors)
        for b in element.parameterBindings:
            if b.source is None:
                raise ValueError(
                    f"{ssp.name}: component {c.name!r} has a parameter binding without a source "
                    "(inline values are not supported)"
                )
            bindings.setdefault(c.name, []).append((b.source, b.parameterValues[0].name))
    connections = [
        (c.startElement, c.startConnector, c.endElement, c.endConnector) for c in checked.ssd.system.connections
    ]
    with zipfile.ZipFile(ssp) as z:
        start, stop, step = _default_experiment(z.read(SSD))
    sets = sorted(
        n[len(SETS_DIR) : -len(".ssv")]
        for n in checked.members
        if n.startswith(SETS_DIR) and n.endswith(".ssv") and "/" not in n[len(SETS_DIR) :]
    )
    return System(
        checked.ssd.system.name,
        components,
        connections,
        _number(ssp, "startTime", start) or 0.0,
        _number(ssp, "stopTime", stop),
        _number(ssp, "baseStepSize", step),
        sets,
        bindings,
    )


_TYPES = {
    "Real": float,
    "Integer": int,
    "Boolean": lambda s: {"true": True, "1": True, "false": False, "0": False}[s.strip()],
}


def _read_ssv(ssp: Path | str, path: str, name: str, prefix: str = "") -> dict:
    """The values of the .ssv file at `path` in the (checked) archive, read with fmpy's read_ssv,
    typed, names prefixed by `prefix`."""
    from fmpy.ssp.ssd import read_ssv

    try:
        parameter_set = read_ssv(str(ssp), resource=path, validate=False)
    except Exception as e:  # lxml's XMLSyntaxError
        why = f"{type(e).__name__}: {e}"
        raise ValueError(f"parameter set {name!r} ({path}): not an SSP parameter set ({why})") from None
    values = {}
    for p in parameter_set.parameters:
        if p.type not in _TYPES:
            raise ValueError(
                f"parameter set {name!r} ({path}): parameter {p.name!r} has no ssv:Real, "
                f"ssv:Integer or ssv:Boolean value (only these are supported)"
            )
        try:
            values[prefix + p.name] = _TYPES[p.type](p.value)
        except (KeyError, TypeError, ValueError, AttributeError):
            raise ValueError(
                f"parameter set {name!r} ({path}): parameter {p.name!r}: {p.value!r} is not an ssv:{p.type} value"
            ) from None
    return values


def _read_set(ssp: Path | str, name: str, system: System) -> dict:
    if name not in system.parameter_sets:
        bound = f" (it binds {', '.join(system.bound_sets)})" if system.bound_sets else ""
        raise ValueError(
            f"{Path(ssp).name} has no parameter set {name!r} under {SETS_DIR}{bound}; its sets are: "
            f"{', '.join(system.parameter_sets) or 'none'}"
        )
    return _read_ssv(ssp, f"{SETS_DIR}{name}.ssv", name)


def bound_values(ssp: Path | str | None = None, system: System | None = None) -> dict:
    """The values the SSD binds to its components, component-qualified, in the order SSP 1.0
    applies them (a later binding wins), checked against the FMUs like any set."""
    ssp = Path(ssp or paths.ssp())
    system = system or read_system(ssp)
    values = {}
    for component, bound in system.bindings.items():
        for source, name in bound:
            values.update(check_values(system, _read_ssv(ssp, source, name, f"{component}."), name))
    return values


def check_values(system: System, values: dict, set_name: str = "given") -> dict:
    """Raises ValueError, naming the parameter set, the variable and the component, unless every
    name is `<component>.<variable>` for a parameter (or input) of that component's FMU with a
    value of its type within its declared range. Returns the values."""
    where = f"parameter set {set_name!r}"
    for qualified, value in values.items():
        element, dot, name = str(qualified).partition(".")
        c = system.components.get(element)
        if not dot or c is None:
            raise ValueError(
                f"{where}: {qualified!r} names no component of the system {system.name!r} (its components "
                f"are {', '.join(system.components)}; names are component-qualified, e.g. 'plant.fault')"
            )
        v = c.variables.get(name)
        if v is None:
            raise ValueError(
                f"{where}: unknown variable {name!r} of component {element!r} ({c.source}, model {c.model.modelName!r})"
            )
        if v.causality not in ("parameter", "input"):
            raise ValueError(
                f"{where}: {name!r} of component {element!r} has causality {v.causality}: "
                f"only parameters and inputs can be set"
            )
        ok = {
            "Real": isinstance(value, (int, float)) and not isinstance(value, bool),
            "Integer": isinstance(value, (int, np.integer)) and not isinstance(value, bool),
            "Boolean": isinstance(value, (bool, np.bool_)),
        }.get(v.type, False)
        if not ok:
            raise ValueError(f"{where}: {name!r} of component {element!r} is {v.type}, got {value!r}")
        if v.type in ("Real", "Integer"):
            lo, hi = (float(v.min) if v.min is not None else -np.inf), (float(v.max) if v.max is not None else np.inf)
            if not (np.isfinite(value) and lo <= value <= hi):
                raise ValueError(
                    f"{where}: {name!r} of component {element!r} = {value!r} lies outside [{v.min}, {v.max}]"
                )
    return values


def load_parameter_set(ssp: Path | str, name: str) -> dict:
    """The values of resources/<name>.ssv inside the SSP: component-qualified name -> float
    (ssv:Real), int (ssv:Integer) or bool (ssv:Boolean), each checked against the model
    description of its component's FMU inside the SSP (ValueError otherwise)."""
    system = read_system(ssp)
    return check_values(system, _read_set(ssp, name, system), name)


def _values(ssp, system: System, parameter_set) -> dict:
    if parameter_set is None:
        return {}
    if isinstance(parameter_set, str):
        return check_values(system, _read_set(ssp, parameter_set, system), parameter_set)
    return check_values(system, dict(parameter_set))


def _experiment(system: System, stop_time, step_size):
    stop = system.stop_time if stop_time is None else float(stop_time)
    step = system.step_size if step_size is None else float(step_size)
    if stop is None or step is None:
        raise ValueError(f"the SSD gives no {'stop time' if stop is None else 'step size'}: pass it")
    if not (step > 0 and stop > system.start_time):
        raise ValueError(f"need step_size > 0 and stop_time > {system.start_time}, got {step}, {stop}")
    return stop, step


def _outputs(system: System, output) -> list:
    """The component-qualified outputs to record, checked."""
    names = list(output)
    for qualified in names:
        element, _, name = qualified.partition(".")
        c = system.components.get(element)
        v = None if c is None else c.variables.get(name)
        if v is None or not (v.causality == "output" or name in c.connectors):
            # fmpy's master wires every input connector, so an unconnected one cannot be added.
            raise ValueError(
                f"output {qualified!r}: not an output (or an input with a connector) of a component "
                f"({', '.join(system.components)})"
            )
        if v.type not in ("Real", "Integer", "Boolean"):
            raise ValueError(f"output {qualified!r}: type {v.type} is not recorded")
    return names


def _with_connectors(ssp: Path, system: System, names: list, directory: Path) -> Path:
    """A copy of the SSP whose SSD also has connectors for `names` (fmpy records connectors only)."""
    missing = [n for n in names if n.partition(".")[2] not in system.components[n.partition(".")[0]].connectors]
    if not missing:
        return ssp
    for prefix, uri in NS.items():
        ET.register_namespace(prefix, uri)
    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read(SSD))
        for qualified in missing:
            element, _, name = qualified.partition(".")
            c = system.components[element]
            v = c.variables[name]
            node = root.find(f"ssd:System/ssd:Elements/ssd:Component[@name='{element}']", NS)
            connectors = node.find("ssd:Connectors", NS)
            if connectors is None:
                connectors = ET.Element(f"{{{NS['ssd']}}}Connectors")
                node.insert(0, connectors)
            k = ET.SubElement(connectors, f"{{{NS['ssd']}}}Connector", name=name, kind=v.causality)
            ET.SubElement(k, f"{{{NS['ssc']}}}{v.type}")
            c.connectors[name] = v.causality
        copy = directory / Path(ssp).name
        with zipfile.ZipFile(copy, "w") as out:
            for info in z.infolist():
                data = (
                    ET.tostring(root, encoding="UTF-8", xml_declaration=True) if info.filename == SSD else z.read(info)
                )
                out.writestr(info, data)
    return copy


def simulate(
    ssp: Path | str | None = None,
    parameter_set: str | dict | None = None,
    stop_time: float | None = None,
    step_size: float | None = None,
    output: list | None = None,
) -> np.ndarray:
    """Runs the system with fmpy's SSP master (fmpy.ssp.simulation.simulate_ssp) from the default
    experiment's start to `stop_time` (default: the SSD's) with `step_size` (default: the SSD's
    osp:FixedStepAlgorithm baseStepSize). simulate_ssp applies one fmpy ParameterSet of
    component-qualified names and ignores the SSD's bindings, so the values are handed to it
    directly: the archive's bound values (`bound_values`: ArmLoop_<set>.ssp runs its set), then
    `parameter_set` over them, the name of an unbound set in the archive (ArmLoop.ssp's
    resources/<name>.ssv) or a dict of component-qualified values. All are checked before
    anything is instantiated.

    `output`: component-qualified variables to record (default: every connector of the SSD);
    variables that have no connector get one in a temporary copy of the SSP.

    Returns fmpy's structured array, one row per step, with one difference: simulate_ssp labels a
    row with the time its step started, but reads the values after the step; here `time` is the
    communication point the values belong to (t_k+1 for the step from t_k)."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, ParameterSet

    ssp = Path(ssp or paths.ssp())
    system = read_system(ssp)
    values = {**bound_values(ssp, system), **_values(ssp, system, parameter_set)}
    stop, step = _experiment(system, stop_time, step_size)
    names = None if output is None else _outputs(system, output)
    # fmpy's set_value turns a Boolean into `value != 0.0`, so the values stay typed (not strings).
    fmpy_set = ParameterSet(
        name=parameter_set if isinstance(parameter_set, str) else "+".join(system.bound_sets) or "given",
        parameters=[Parameter(name=k, value=v) for k, v in values.items()],
    )
    directory = Path(tempfile.mkdtemp(prefix="ftc_ssp_"))
    try:
        path = ssp if names is None else _with_connectors(ssp, system, names, directory)
        result = simulate_ssp(
            str(path), start_time=system.start_time, stop_time=stop, step_size=step, parameter_set=fmpy_set
        )
    finally:
        shutil.rmtree(directory, ignore_errors=True)
    result["time"] += step
    if names is not None:
        result = result[["time", *names]]
    return result


def simulate_libcosim(
    ssp: Path | str | None = None,
    parameter_set: str | dict | None = None,
    stop_time: float | None = None,
    step_size: float | None = None,
    output: list | None = None,
) -> np.ndarray:
    """Runs the system with libcosim (libcosimpy's CosimExecution.from_ssp_file: its fixed-step
    algorithm and step size come from the SSD's osp:FixedStepAlgorithm annotation unless
    `step_size` is given). libcosim applies the component-level bindings itself (each
    component's first: ArmLoop_<set>.ssp runs its set); `parameter_set`, the name of an unbound set
    in the archive (ArmLoop.ssp's resources/<name>.ssv) or a dict of component-qualified values,
    is applied over them through its API as initial values.

    `output`: component-qualified Real variables to record (default: plant.q[i], controller.q_des[i],
    controller.tau[i]). Returns a structured array like `simulate`'s: `time` and one column per
    output, sampled after every step."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    ssp = Path(ssp or paths.ssp())
    system = read_system(ssp)
    values = _values(ssp, system, parameter_set)
    stop, step = _experiment(system, stop_time, step_size)
    names = _outputs(system, output or _loop_outputs(system))
    for n in names:
        if system.components[n.partition(".")[0]].variables[n.partition(".")[2]].type != "Real":
            raise ValueError(f"output {n!r}: only Real variables are recorded from libcosim")

    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_ssp_file(str(ssp), step_size=None if step_size is None else int(round(step * NANOS)))
    index = {name: ex.slave_index_from_instance_name(name) for name in system.components}

    def reference(qualified):
        element, _, name = qualified.partition(".")
        v = system.components[element].variables[name]
        return index[element], v.valueReference, v.type

    setters = {"Real": ex.real_initial_value, "Integer": ex.integer_initial_value, "Boolean": ex.boolean_initial_value}
    for qualified, value in values.items():
        slave, vr, kind = reference(qualified)
        if not setters[kind](slave, vr, value):
            raise RuntimeError(f"libcosim refused the initial value {qualified} = {value!r}")
    steps = int(round((stop - system.start_time) / step))
    observer = CosimObserver.create_time_series(buffer_size=steps + 2)
    ex.add_observer(observer)
    for n in names:
        slave, vr, _ = reference(n)
        observer.start_time_series(slave, value_reference=vr, variable_type=CosimVariableType.REAL)
    if not ex.simulate_until(target_time=int(round(stop * NANOS))):
        raise RuntimeError(f"libcosim stopped before t = {stop}: {ex.status()}")
    columns, t = {}, None
    for n in names:
        slave, vr, _ = reference(n)
        # From step 1: libcosimpy trims its buffers at the first step number 0.
        times, _, samples = observer.time_series_real_samples(
            slave, value_reference=vr, from_step=1, sample_count=steps + 1
        )
        columns[n] = np.asarray(samples, dtype=float)
        t = np.asarray(times, dtype=np.int64) / NANOS
    result = np.empty(len(t), dtype=[("time", float)] + [(n, float) for n in names])
    result["time"] = t
    for n in names:
        result[n] = columns[n]
    return result


def simulate_ecos(
    ssp: Path | str | None = None,
    parameter_set: str | dict | None = None,
    stop_time: float | None = None,
    step_size: float | None = None,
    output: list | None = None,
) -> np.ndarray:
    """Runs the system with ecos (ecospy's EcosSimulation(ssp_path=...), its fixed-step master at
    `step_size`, default the SSD's osp:FixedStepAlgorithm baseStepSize; ecos reads no step from an
    SSD). ecos applies a set bound to the components only when it is named in
    `init(parameter_set=...)`, and nothing for a name it does not know; here `parameter_set` is
    that name (default: the archive's bound set, so that ArmLoop_<set>.ssp runs its set), refused
    unless the archive binds it, or a dict of component-qualified values, set before
    initialisation. Unbound sets (ArmLoop.ssp's resources/*.ssv) ecos cannot apply: run
    `archive(name)`.

    `output`: component-qualified Real variables to record (default: plant.q[i],
    controller.q_des[i], controller.tau[i]). Returns a structured array like `simulate`'s, `time`
    being ecos' clock (a sum of steps) after every step."""
    from ftc import ecos

    ssp = Path(ssp or paths.ssp())
    system = read_system(ssp)
    bound = system.bound_sets
    name, values = None, {}
    if isinstance(parameter_set, str) or parameter_set is None:
        name = parameter_set if parameter_set is not None else (bound[0] if len(bound) == 1 else None)
        if parameter_set is None and len(bound) > 1:
            raise ValueError(f"{ssp.name} binds the sets {', '.join(bound)}: name the one ecos is to apply")
        if parameter_set is not None and parameter_set not in bound:
            hint = f"; ArmLoop_{parameter_set}.ssp binds it" if parameter_set in system.parameter_sets else ""
            raise ValueError(
                f"ecos applies only parameter sets bound to the components of the SSD, by name: {ssp.name} "
                f"binds {', '.join(bound) or 'none'}, not {parameter_set!r}{hint}"
            )
    else:
        values = check_values(system, dict(parameter_set))
    stop, step = _experiment(system, stop_time, step_size)
    names = _outputs(system, output or _loop_outputs(system))
    for n in names:
        if system.components[n.partition(".")[0]].variables[n.partition(".")[2]].type != "Real":
            raise ValueError(f"output {n!r}: only Real variables are recorded from ecos")
    ecospy = ecos.load()
    with ecospy.EcosSimulation(ssp_path=str(ssp), step_size=step) as sim:
        for qualified, value in values.items():
            ecos.set_value(sim, qualified.replace(".", "::", 1), value)
        identifiers = {n.replace(".", "::", 1): "Real" for n in names}
        result = ecos.run(sim, identifiers, stop - system.start_time, step, name, system.start_time)
    result.dtype.names = ("time", *names)
    return result


def _loop_outputs(system: System) -> list:
    """What the runners record by default: plant.q[i], controller.q_des[i], controller.tau[i] for
    every joint of the system."""
    signals = (("plant", "q"), ("controller", "q_des"), ("controller", "tau"))
    return [f"{c}.{v}[{i}]" for c, v in signals for i in range(1, system.joints + 1)]


def rmse(result: np.ndarray, start: float = 3.0) -> np.ndarray:
    """RMSE per joint of plant.q[i] - controller.q_des[i] over time >= start (as ftc.master.Run.rmse),
    for every joint i the result holds both of."""
    mask = result["time"] >= start - 1e-9
    names = set(result.dtype.names)
    n = 0
    while f"plant.q[{n + 1}]" in names and f"controller.q_des[{n + 1}]" in names:
        n += 1
    if n == 0:
        raise ValueError("rmse needs plant.q[i] and controller.q_des[i] in the result")
    return np.array(
        [
            np.sqrt(np.mean((result[f"plant.q[{i}]"] - result[f"controller.q_des[{i}]"])[mask] ** 2))
            for i in range(1, n + 1)
        ]
    )
