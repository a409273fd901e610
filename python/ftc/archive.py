"""FMUs and SSPs checked whole before anything reads or extracts them.

An FMU or an SSP is a zip archive that fmpy, libcosim or ecos unpacks into a folder of its own.
Whatever ftc hands to one of them, or reads itself, passes `check_fmu` or `check_ssp` first, and
nothing is extracted from an archive that fails. Every member must be:

- a relative path: no leading '/', no drive ('C:'), no backslash, no NUL, no empty, '.' or '..'
  segment, so that it lands inside the folder it is unpacked into;
- a regular file or a folder: no symbolic link, FIFO or device (Unix mode bits in the entry);
- named once, unencrypted, stored or deflated, and whole (its data matches its CRC);
- within the caps, taken from the sizes the archive declares (Python's reader never inflates a
  member past its declared size, so a member that lies is cut short and fails its CRC):
  `MAX_MEMBERS` members, `MAX_MEMBER_BYTES` per member, `MAX_TOTAL_BYTES` for an archive and, for
  an SSP, its components' FMUs together, `MAX_XML_BYTES` for each document ftc parses
  (modelDescription.xml; SystemStructure.ssd and every .ssv, .ssm, .ssb of an SSP).

An SSP's components must be FMUs inside it: a source that is a member of the archive (relative to
its root, as SystemStructure.ssd is), itself an FMU that passes the same checks; an SSP nested as a
component is refused, naming the component and its source.

Every refusal is an ArchiveError (a ValueError) naming the archive, the member or component, and why.
"""

from __future__ import annotations

import stat
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

MAX_MEMBERS = 10_000
MAX_MEMBER_BYTES = 1 << 30  # 1 GiB
MAX_TOTAL_BYTES = 2 << 30  # 2 GiB
MAX_XML_BYTES = 16 << 20  # 16 MiB
SSD = "SystemStructure.ssd"
MODEL_DESCRIPTION = "modelDescription.xml"
SSP_DOCUMENTS = (".ssd", ".ssv", ".ssm", ".ssb")
SSP_TYPES = ("application/x-ssp-package", "application/x-ssp-definition")
_METHODS = {zipfile.ZIP_STORED: "stored", zipfile.ZIP_DEFLATED: "deflated"}
_CHUNK = 1 << 20


class ArchiveError(ValueError):
    """An FMU or SSP that ftc does not read or extract: the archive, what in it, and why."""


def _size(n: int) -> str:
    for unit, shift in (("GiB", 30), ("MiB", 20), ("KiB", 10)):
        if n >= 1 << shift:
            return f"{n / (1 << shift):.3g} {unit}"
    return f"{n} bytes"


@dataclass
class Budget:
    """What the archives of one FMU or SSP may hold together: members are counted against it as
    they are checked."""

    bytes_left: int = MAX_TOTAL_BYTES

    def take(self, where: str, n: int) -> None:
        if n > self.bytes_left:
            raise ArchiveError(
                f"{where}: the archive inflates to more than {_size(MAX_TOTAL_BYTES)} in all "
                f"(the cap of what ftc unpacks for one FMU or SSP)"
            )
        self.bytes_left -= n


def _member_name_problem(name: str) -> str | None:
    """Why a member name could land outside the folder it is unpacked into, or None."""
    if not name:
        return "an empty name"
    if "\x00" in name:
        return "a NUL character in its name"
    if "\\" in name:
        return "a backslash in its name (a folder separator on Windows)"
    if name.startswith("/"):
        return "an absolute path"
    if len(name) >= 2 and name[1] == ":":
        return "a drive letter"
    segments = name.rstrip("/").split("/")
    if any(s in ("", ".", "..") for s in segments):
        return "an empty, '.' or '..' path segment"
    return None


def _kind_problem(info: zipfile.ZipInfo) -> str | None:
    """Why an entry is not a plain file or folder (its Unix mode bits), or None."""
    mode = info.external_attr >> 16
    if info.create_system != 3 or mode == 0:  # no Unix mode recorded: a file or a folder
        return None
    kind = stat.S_IFMT(mode)
    if kind in (0, stat.S_IFREG, stat.S_IFDIR):
        return None
    if kind == stat.S_IFLNK:
        return "a symbolic link"
    return "a special file (FIFO, device or socket)"


def _open(path: Path, what: str) -> zipfile.ZipFile:
    """The archive at `path`, a regular file (a FIFO would block the reader, a device never ends)."""
    try:
        st = path.stat()
    except OSError as e:
        raise ArchiveError(f"{path}: cannot read the {what}: {e.strerror}") from None
    if not stat.S_ISREG(st.st_mode):
        raise ArchiveError(f"{path}: the {what} is not a regular file")
    try:
        return zipfile.ZipFile(path)
    except zipfile.BadZipFile as e:
        raise ArchiveError(f"{path}: the {what} is not a zip archive ({e}): write it again") from None
    except OSError as e:
        raise ArchiveError(f"{path}: cannot read the {what}: {e.strerror or e}") from None


def _members(z: zipfile.ZipFile, where: str, budget: Budget, documents: tuple) -> dict:
    """Every entry of `z` checked (name, kind, size, method), then read through to its CRC; the
    entries by name. `documents`: name suffixes capped at MAX_XML_BYTES."""
    infos = z.infolist()
    if len(infos) > MAX_MEMBERS:
        raise ArchiveError(f"{where}: {len(infos)} members, more than the {MAX_MEMBERS} ftc unpacks")
    found = {}
    for info in infos:
        name = info.filename
        at = f"{where}: member {name!r}"
        problem = _member_name_problem(name) or _kind_problem(info)
        if problem:
            raise ArchiveError(f"{at} is refused: {problem}")
        if name in found:
            raise ArchiveError(f"{at} is in the archive twice: which one a host takes is its own choice")
        if info.flag_bits & 0x1:
            raise ArchiveError(f"{at} is encrypted")
        if info.compress_type not in _METHODS:
            raise ArchiveError(f"{at} is compressed by method {info.compress_type}: only stored and deflated are read")
        if name.endswith(documents) and info.file_size > MAX_XML_BYTES:
            raise ArchiveError(
                f"{at} inflates to {_size(info.file_size)}, more than the {_size(MAX_XML_BYTES)} "
                "of a document ftc reads"
            )
        if info.file_size > MAX_MEMBER_BYTES:
            raise ArchiveError(f"{at} inflates to {_size(info.file_size)}, more than {_size(MAX_MEMBER_BYTES)}")
        budget.take(where, info.file_size)
        found[name] = info
    for info in infos:
        _read_through(z, info, f"{where}: member {info.filename!r}")
    return found


def _read_through(z: zipfile.ZipFile, info: zipfile.ZipInfo, at: str) -> None:
    """Reads a member to its end (never past its declared size) so that zipfile checks its CRC."""
    if info.is_dir():
        return
    try:
        with z.open(info) as f:
            while f.read(_CHUNK):
                pass
    except (zipfile.BadZipFile, EOFError, OSError, ValueError) as e:
        raise ArchiveError(f"{at} is damaged ({e}): write the archive again") from None


@dataclass
class Fmu:
    """A checked FMU: where it is (a file, or a member of an SSP) and its entries."""

    where: str
    members: dict = field(default_factory=dict)


def _check_fmu_zip(z: zipfile.ZipFile, where: str, budget: Budget, nested_ssp: str | None = None) -> Fmu:
    """The entries of an FMU checked; an archive with no modelDescription.xml is no FMU, and one
    that holds a SystemStructure.ssd instead is an SSP (`nested_ssp`: the refusal to give then)."""
    members = _members(z, where, budget, (MODEL_DESCRIPTION,))
    if MODEL_DESCRIPTION not in members:
        if SSD in members and nested_ssp:
            raise ArchiveError(nested_ssp)
        what = f"it holds {SSD}: an SSP, not an FMU" if SSD in members else "not an FMU"
        raise ArchiveError(f"{where}: no {MODEL_DESCRIPTION} at the root: {what}")
    return Fmu(where, members)


# Archives checked in this process, by what identifies a file's content on disk (device, inode,
# size, modification time): the master checks an FMU when it reads its description and again
# when it unpacks it, a test suite runs the same FMUs hundreds of times. A file rewritten since
# is checked again.
_CHECKED: dict = {}
_REMEMBERED = 64


def _identity(path: Path) -> tuple | None:
    try:
        st = path.stat()
    except OSError:
        return None  # _open says why
    return (str(path.resolve()), st.st_dev, st.st_ino, st.st_size, st.st_mtime_ns)


def _remembered(kind: str, path: Path, check):
    key = _identity(path)
    if key is not None and (kind, key) in _CHECKED:
        return _CHECKED[(kind, key)]
    result = check(path)
    if key is not None:
        if len(_CHECKED) >= _REMEMBERED:
            _CHECKED.pop(next(iter(_CHECKED)))
        _CHECKED[(kind, key)] = result
    return result


def check_fmu(fmu: Path | str) -> Fmu:
    """The FMU at `fmu` checked whole (see the module); ArchiveError otherwise."""

    def check(path: Path) -> Fmu:
        with _open(path, "FMU") as z:
            return _check_fmu_zip(z, str(path), Budget())

    return _remembered("FMU", Path(fmu), check)


@dataclass
class Component:
    """A component of a checked SSP: its name, its source (a member of the archive) and type."""

    name: str
    source: str
    type: str | None


@dataclass
class Ssp:
    """A checked SSP: its entries, fmpy's reading of its SystemStructure.ssd, and its components."""

    path: Path
    members: dict
    ssd: object  # fmpy.ssp.ssd.SystemStructureDescription
    components: list  # [Component], in the SSD's order


def _source_problem(source: str | None, members: dict) -> str | None:
    """Why a component's source is not an FMU inside the archive, or None."""
    if source is None:
        return "has no source"
    if "://" in source or source.startswith(("file:", "urn:")):
        return "is a URI: ftc runs the FMUs the SSP holds, by their path in it"
    problem = _member_name_problem(source.removeprefix("./"))
    if problem:
        return f"is refused: {problem} (a source lies inside the archive, relative to its root)"
    if source.removeprefix("./") not in members:
        return "names no member of the archive"
    return None


def check_ssp(ssp: Path | str) -> Ssp:
    """The SSP at `ssp` checked whole, its components' FMUs included (see the module), and its
    SystemStructure.ssd read by fmpy (read_ssd); ArchiveError otherwise."""
    return _remembered("SSP", Path(ssp), _check_ssp)


def _check_ssp(ssp: Path) -> Ssp:
    from fmpy.ssp.ssd import Component as SsdComponent
    from fmpy.ssp.ssd import System as SsdSystem
    from fmpy.ssp.ssd import read_ssd

    path = Path(ssp)
    where = str(path)
    budget = Budget()
    with _open(path, "SSP") as z:
        members = _members(z, where, budget, SSP_DOCUMENTS)
        if SSD not in members:
            raise ArchiveError(f"{where}: no {SSD} at the root: not an SSP")
        # fmpy opens every bound .ssv by its source: each must be a member first.
        _check_bindings(z.read(SSD), members, where)
        try:
            ssd = read_ssd(str(path), validate=False)
        except Exception as e:  # lxml's XMLSyntaxError, or an element fmpy cannot take
            raise ArchiveError(f"{where}: {SSD} cannot be read: {type(e).__name__}: {e}") from None
        components = []
        for element in ssd.system.elements:
            if isinstance(element, SsdSystem):
                raise ArchiveError(
                    f"{where}: the system holds the subsystem {element.name!r}: ftc runs one flat system"
                )
            if not isinstance(element, SsdComponent):
                continue
            c = Component(element.name, element.source, element.type)
            at = f"{where}: component {c.name!r} (source {c.source!r})"
            problem = _source_problem(c.source, members)
            if problem:
                raise ArchiveError(f"{at} {problem}")
            source = c.source.removeprefix("./")
            nested = f"{at} is an SSP nested as a component: ftc runs systems of FMUs only"
            if c.type in SSP_TYPES or source.lower().endswith((".ssp", ".ssd")):
                raise ArchiveError(nested)
            try:
                with z.open(members[source]) as f, zipfile.ZipFile(f) as inner:
                    _check_fmu_zip(inner, f"{where}: component {c.name!r}: {source}", budget, nested)
            except zipfile.BadZipFile as e:
                raise ArchiveError(f"{at} is not an FMU: not a zip archive ({e})") from None
            c.source = source
            components.append(c)
    return Ssp(path, members, ssd, components)


def _check_bindings(ssd: bytes, members: dict, where: str) -> None:
    """Every ParameterBinding, SignalDictionary and ParameterMapping source of the SSD names a
    member of the archive (fmpy opens them by name)."""
    from lxml import etree

    try:
        root = etree.fromstring(ssd, etree.XMLParser(resolve_entities=False, no_network=True))
    except etree.XMLSyntaxError as e:
        raise ArchiveError(f"{where}: {SSD} is not well-formed XML: {e}") from None
    ns = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
    for tag in ("ParameterBinding", "ParameterMapping", "SignalDictionary"):
        for node in root.iter(ns + tag):
            source = node.get("source")
            if source is None:
                continue
            problem = _source_problem(source, members)
            if problem:
                owner = node.getparent().getparent() if tag == "ParameterBinding" else node.getparent()
                name = owner.get("name") if owner is not None else None
                raise ArchiveError(f"{where}: the {tag} of {name!r} with source {source!r} {problem}")


def model_description(fmu: Path | str, validate: bool = True):
    """fmpy's ModelDescription of the FMU at `fmu`, after check_fmu."""
    from fmpy import read_model_description

    check_fmu(fmu)
    try:
        return read_model_description(str(fmu), validate=validate)
    except Exception as e:  # lxml's XMLSyntaxError, fmpy's validation message
        raise ArchiveError(f"{fmu}: its {MODEL_DESCRIPTION} cannot be read: {type(e).__name__}: {e}") from None


def member_model_description(ssp: Ssp, component: Component, validate: bool = False):
    """fmpy's ModelDescription of a checked SSP's component, read from inside the archive."""
    from fmpy import read_model_description

    with zipfile.ZipFile(ssp.path) as z, z.open(ssp.members[component.source]) as f:
        try:
            return read_model_description(f, validate=validate)
        except Exception as e:
            raise ArchiveError(
                f"{ssp.path}: component {component.name!r} ({component.source}): its {MODEL_DESCRIPTION} cannot be "
                f"read: {type(e).__name__}: {e}"
            ) from None


def extract_fmu(fmu: Path | str, directory: Path | str) -> str:
    """The FMU at `fmu` unpacked into `directory` (fmpy's extract), after check_fmu."""
    from fmpy import extract

    check_fmu(fmu)
    return extract(str(fmu), unzipdir=str(directory))
