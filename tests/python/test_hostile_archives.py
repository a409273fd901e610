"""Hostile FMUs and SSPs (issue 23, items 8-11, and the cases around them): everything in ftc that
reads or unpacks an archive checks every member first (ftc.archive) and refuses, with a
ValueError naming the archive, the member or component and why, before any host runs or unpacks
anything:

- zip-slip through ftc.ssp.simulate_libcosim: members `../../…/x` in the SSP and in an FMU inside it
  (item 8), and absolute names, drive letters, backslashes, '.' segments, links, FIFOs, duplicates;
- a component source outside the archive (`../../<dir>/ArmPlant.fmu`, which the archive also holds
  as a member) run by ftc.ssp.simulate (item 9), a URI, a name no member has;
- a deflate bomb: SystemStructure.ssd inflating to 1.5 GiB, refused from its declared size without
  inflating it (item 10), and the other caps (per member, in all, member count, a member that lies
  about its size);
- an SSP nested as a component (item 11), by its name or inside a member named .fmu;
- the same checks on single FMUs through ftc.master (a truncated FMU, a link, a FIFO, a zip-slip
  member) and ftc.ecos, and an SSD's external entity left unresolved.
"""

from __future__ import annotations

import os
import shutil
import stat
import struct
import subprocess
import sys
import zipfile
import zlib
from pathlib import Path

import pytest

import packaged
from ftc import archive, ecos, master, ssp

PER_SET = packaged.SSP_DIR / "ArmLoop_case2_jacobi.ssp"
UP = "../" * 24  # from any temporary folder up to the root


def copy_with(source: Path, target: Path, replace: dict | None = None, extra: list | None = None) -> Path:
    """A copy of the zip `source` with some members' data replaced ({name: bytes}) and entries
    added ([(ZipInfo or name, bytes)]), each member as it was stored."""
    replace = replace or {}
    with zipfile.ZipFile(source) as src, zipfile.ZipFile(target, "w") as out:
        for info in src.infolist():
            out.writestr(info, replace.get(info.filename, src.read(info)))
        for entry, data in extra or []:
            out.writestr(entry, data)
    return target


def small_fmu(path: Path, extra: list | None = None) -> Path:
    """An FMU that is the plant's modelDescription.xml alone (and `extra`): what ftc reads of an FMU
    before anything runs, at a fraction of the bytes to write and check."""
    with zipfile.ZipFile(packaged.PLANT) as src, zipfile.ZipFile(path, "w") as out:
        out.writestr(src.getinfo("modelDescription.xml"), src.read("modelDescription.xml"))
        for name, data in extra or []:
            out.writestr(name, data)
    return path


def entry(name: str, mode: int | None = None) -> zipfile.ZipInfo:
    info = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
    if mode is not None:
        info.create_system = 3  # Unix: the mode bits are in the high half of external_attr
        info.external_attr = mode << 16
    return info


def with_ssd(tmp_path: Path, edit, name="crafted.ssp", extra=None, source=PER_SET) -> Path:
    """A copy of the per-set SSP whose SystemStructure.ssd is edit(text)."""
    with zipfile.ZipFile(source) as z:
        text = z.read("SystemStructure.ssd").decode()
    return copy_with(source, tmp_path / name, {"SystemStructure.ssd": edit(text).encode()}, extra)


def declare_size(path: Path, member: str, size: int) -> None:
    """Rewrites the uncompressed size the central directory declares for `member` (what readers
    trust), leaving the data as it is."""
    data = bytearray(path.read_bytes())
    end = data.rfind(b"PK\x05\x06")
    count, _, offset = struct.unpack_from("<HII", data, end + 10)
    at = offset
    for _ in range(count):
        assert data[at : at + 4] == b"PK\x01\x02"
        n, m, k = struct.unpack_from("<HHH", data, at + 28)
        if data[at + 46 : at + 46 + n].decode() == member:
            struct.pack_into("<I", data, at + 24, size)
            path.write_bytes(bytes(data))
            return
        at += 46 + n + m + k
    raise KeyError(member)


# ------------------------------------------------------------------------------------------------
# Item 8: zip-slip through libcosim
# ------------------------------------------------------------------------------------------------


def test_a_member_escaping_the_ssp_is_refused_before_libcosim_unpacks_it(tmp_path):
    outside = tmp_path / "outside"
    outside.mkdir()
    crafted = copy_with(PER_SET, tmp_path / "slip.ssp", extra=[(f"{UP}{str(outside)[1:]}/from_ssp", b"escaped")])
    with pytest.raises(
        ValueError, match=r"slip\.ssp: member '(\.\./)+.*/from_ssp' is refused: an empty, '\.' or '\.\.'"
    ):
        ssp.simulate_libcosim(crafted, stop_time=0.01)
    assert not list(outside.iterdir()), "nothing was written outside"


def test_a_member_escaping_an_fmu_inside_the_ssp_is_refused_before_libcosim_unpacks_it(tmp_path):
    outside = tmp_path / "outside"
    outside.mkdir()
    plant = copy_with(packaged.PLANT, tmp_path / "ArmPlant.fmu", extra=[(f"{UP}{str(outside)[1:]}/from_fmu", b"x")])
    crafted = copy_with(PER_SET, tmp_path / "slip.ssp", {"resources/ArmPlant.fmu": plant.read_bytes()})
    with pytest.raises(ValueError, match=r"component 'plant': resources/ArmPlant\.fmu: member '(\.\./)+.*from_fmu'"):
        ssp.simulate_libcosim(crafted, stop_time=0.01)
    assert not list(outside.iterdir()), "nothing was written outside"


@pytest.mark.parametrize(
    "name, why",
    [
        ("/tmp/absolute", "an absolute path"),
        ("C:/windows/x", "a drive letter"),
        ("resources\\..\\..\\x", "a backslash"),
        ("resources/./x", r"an empty, '\.' or '\.\.' path segment"),
        ("resources//x", r"an empty, '\.' or '\.\.' path segment"),
    ],
)
def test_member_names_that_could_land_outside_are_refused_in_every_runner(tmp_path, nothing_runs, name, why):
    crafted = copy_with(PER_SET, tmp_path / "names.ssp", extra=[(entry(name), b"x")])
    for run in (ssp.simulate, ssp.simulate_libcosim, ssp.simulate_ecos, ssp.read_system):
        with pytest.raises(ValueError, match=f"member '.*' is refused: {why}"):
            run(crafted)


@pytest.mark.parametrize(
    "mode, why", [(0o120777, "a symbolic link"), (0o010644, "a special file"), (0o060644, "a special file")]
)
def test_a_link_or_special_file_entry_is_refused(tmp_path, nothing_runs, mode, why):
    crafted = copy_with(PER_SET, tmp_path / "link.ssp", extra=[(entry("resources/passwd", mode), b"/etc/passwd")])
    with pytest.raises(ValueError, match=f"member 'resources/passwd' is refused: {why}"):
        ssp.simulate_libcosim(crafted)
    fmu = small_fmu(tmp_path / "ArmPlant.fmu", extra=[(entry("resources/x", mode), b"/etc/passwd")])
    with pytest.raises(ValueError, match=f"member 'resources/x' is refused: {why}"):
        master.closed_loop(plant_fmu=fmu, stop_time=0.01)


def test_a_member_twice_is_refused(tmp_path, nothing_runs):
    with zipfile.ZipFile(PER_SET) as z:
        ssd = z.read("SystemStructure.ssd")
    with pytest.warns(UserWarning, match="Duplicate name"):
        crafted = copy_with(PER_SET, tmp_path / "twice.ssp", extra=[("SystemStructure.ssd", ssd)])
    with pytest.raises(ValueError, match="member 'SystemStructure.ssd' is in the archive twice"):
        ssp.simulate(crafted)


# ------------------------------------------------------------------------------------------------
# Item 9: a component from outside the archive
# ------------------------------------------------------------------------------------------------


def test_a_component_source_outside_the_ssp_is_refused_and_nothing_runs(tmp_path, nothing_runs):
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    shutil.copy(packaged.PLANT, elsewhere / "ArmPlant.fmu")
    source = f"{UP}{str(elsewhere)[1:]}/ArmPlant.fmu"
    # The archive also holds a member of that name, which the old reader took for the component.
    crafted = with_ssd(
        tmp_path,
        lambda t: t.replace('source="resources/ArmPlant.fmu"', f'source="{source}"'),
        extra=[(source, packaged.PLANT.read_bytes())],
    )
    pattern = r"component 'plant' \(source '(\.\./)+.*ArmPlant\.fmu'\)|member '(\.\./)+.*ArmPlant\.fmu' is refused"
    for run in (ssp.simulate, ssp.simulate_libcosim, ssp.simulate_ecos, ssp.read_system):
        with pytest.raises(ValueError, match=pattern):
            run(crafted)
    # Without that member: the source itself is refused, naming the component.
    bare = with_ssd(tmp_path, lambda t: t.replace('source="resources/ArmPlant.fmu"', f'source="{source}"'), "bare.ssp")
    with pytest.raises(ValueError, match=r"component 'plant' \(source '(\.\./)+.*'\) is refused: an empty, '\.' or"):
        ssp.simulate(bare)


@pytest.mark.parametrize(
    "source, why",
    [
        ("file:///tmp/ArmPlant.fmu", "is a URI"),
        ("resources/NoSuch.fmu", "names no member of the archive"),
        ("/resources/ArmPlant.fmu", "an absolute path"),
    ],
)
def test_a_component_source_that_is_no_member_is_refused(tmp_path, nothing_runs, source, why):
    crafted = with_ssd(tmp_path, lambda t: t.replace('source="resources/ArmPlant.fmu"', f'source="{source}"'))
    with pytest.raises(ValueError, match=f"component 'plant' \\(source '{source}'\\) .*{why}"):
        ssp.simulate(crafted)


def test_a_binding_source_outside_the_ssp_is_refused(tmp_path, nothing_runs):
    crafted = with_ssd(
        tmp_path, lambda t: t.replace('source="resources/case2_jacobi/plant.ssv"', 'source="../../etc/plant.ssv"')
    )
    with pytest.raises(ValueError, match=r"ParameterBinding of 'plant' with source '\.\./\.\./etc/plant\.ssv' is"):
        ssp.simulate(crafted)


# ------------------------------------------------------------------------------------------------
# Item 10: sizes
# ------------------------------------------------------------------------------------------------

BOMB = r"""
import resource, sys
resource.setrlimit(resource.RLIMIT_AS, (3 << 30, 3 << 30))  # the inflated SSD would not fit beside the rest
from ftc import ssp
try:
    ssp.read_system(sys.argv[1])
except ValueError as e:
    print("refused:", e)
print("peak", resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)
"""


def write_zip(path: Path, members: list) -> None:
    """A zip of raw members [(name, method, crc32, uncompressed size, the bytes as stored)], written
    by hand: zipfile would have to deflate 1.5 GiB to write the bomb."""
    with path.open("wb") as f:
        central = []
        for name, method, crc, size, raw in members:
            offset, encoded = f.tell(), name.encode()
            header = (method, 0, 0x21, crc, len(raw), size, len(encoded))
            f.write(struct.pack("<IHHHHHIIIHH", 0x04034B50, 20, 0, *header, 0) + encoded)
            f.write(raw)
            central.append(struct.pack("<IHHHHHHIIIHHHHHII", 0x02014B50, 20, 20, 0, *header, 0, 0, 0, 0, 0, offset))
            central[-1] += encoded
        start = f.tell()
        f.write(b"".join(central))
        f.write(struct.pack("<IHHHHIIH", 0x06054B50, 0, 0, len(central), len(central), f.tell() - start, start, 0))


def test_an_ssd_deflate_bomb_is_refused_before_it_is_inflated(tmp_path):
    """An SSP of about 9 MB (the two FMUs, and an SSD of 1.5 GiB of zeros deflated to 1.6 MB: one
    deflated MiB, flushed to a byte boundary, 1536 times) is refused from the size its SSD declares:
    read_system never inflates it (peak memory far below it, under an address-space limit of 3 GiB)."""
    compressor = zlib.compressobj(9, zlib.DEFLATED, -15)
    block = compressor.compress(bytes(1 << 20)) + compressor.flush(zlib.Z_FULL_FLUSH)
    crc = 0
    for _ in range(1536):
        crc = zlib.crc32(bytes(1 << 20), crc)
    members = [("SystemStructure.ssd", zipfile.ZIP_DEFLATED, crc, 1536 << 20, block * 1536 + compressor.flush())]
    with zipfile.ZipFile(PER_SET) as src:
        for info in src.infolist()[1:]:
            data = src.read(info)
            members.append((info.filename, zipfile.ZIP_STORED, zlib.crc32(data), len(data), data))
    bomb = tmp_path / "bomb.ssp"
    write_zip(bomb, members)
    assert bomb.stat().st_size < 12 << 20
    r = subprocess.run([sys.executable, "-c", BOMB, str(bomb)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "refused:" in r.stdout and "member 'SystemStructure.ssd' inflates to 1.5 GiB" in r.stdout, r.stdout
    assert f"more than the {archive.MAX_XML_BYTES >> 20} MiB of a document" in r.stdout, r.stdout
    peak_kib = int(r.stdout.split("peak")[1])
    assert peak_kib < 1 << 20, f"peak RSS {peak_kib} KiB: inflated?"


def test_every_cap_is_checked_on_the_declared_sizes(tmp_path, nothing_runs):
    fmu = small_fmu(tmp_path / "ArmPlant.fmu", extra=[("resources/big.bin", b"x" * 100)])
    declare_size(fmu, "resources/big.bin", archive.MAX_MEMBER_BYTES + 1)
    with pytest.raises(ValueError, match=r"member 'resources/big\.bin' inflates to 1 GiB, more than 1 GiB"):
        master.closed_loop(plant_fmu=fmu, stop_time=0.01)
    two = small_fmu(tmp_path / "Two.fmu", extra=[("a.bin", b"x"), ("b.bin", b"y")])
    declare_size(two, "a.bin", archive.MAX_MEMBER_BYTES)
    declare_size(two, "b.bin", archive.MAX_MEMBER_BYTES)
    with pytest.raises(ValueError, match=r"inflates to more than 2 GiB in all"):
        archive.check_fmu(two)
    xml = small_fmu(tmp_path / "Xml.fmu")
    declare_size(xml, "modelDescription.xml", archive.MAX_XML_BYTES + 1)
    with pytest.raises(ValueError, match=r"member 'modelDescription\.xml' inflates to 16 MiB, more than the 16 MiB"):
        archive.model_description(xml)


def test_an_archive_of_too_many_members_is_refused(tmp_path, nothing_runs):
    many = [(f"resources/{i}", b"") for i in range(archive.MAX_MEMBERS)]
    crafted = small_fmu(tmp_path / "Many.fmu", extra=many)
    cap = archive.MAX_MEMBERS
    with pytest.raises(ValueError, match=rf"Many\.fmu: {cap + 1} members, more than the {cap} ftc unpacks"):
        master.Slave(crafted, "many")


def test_a_member_that_lies_about_its_size_is_cut_short_and_refused(tmp_path, nothing_runs):
    """Python's reader stops at the declared size, so a member whose data inflates past it fails
    its CRC: refused as damaged, never read whole."""
    crafted = small_fmu(tmp_path / "Lies.fmu", extra=[("resources/lies.bin", b"z" * 1_000_000)])
    declare_size(crafted, "resources/lies.bin", 10)
    with pytest.raises(ValueError, match=r"member 'resources/lies\.bin' is damaged .*: write the archive again"):
        master.closed_loop(plant_fmu=crafted, stop_time=0.01)


# ------------------------------------------------------------------------------------------------
# Item 11: an SSP nested as a component
# ------------------------------------------------------------------------------------------------


def test_an_ssp_nested_as_a_component_is_refused_naming_the_component_and_its_source(tmp_path, nothing_runs):
    crafted = with_ssd(
        tmp_path,
        lambda t: t.replace('source="resources/ArmPlant.fmu"', 'source="resources/Inner.ssp"'),
        extra=[("resources/Inner.ssp", packaged.SSP.read_bytes())],
    )
    message = r"component 'plant' \(source 'resources/Inner\.ssp'\) is an SSP nested as a component"
    for run in (ssp.read_system, ssp.simulate, ssp.simulate_libcosim, ssp.simulate_ecos):
        with pytest.raises(ValueError, match=message):
            run(crafted)
    with pytest.raises(ValueError, match=message):
        ssp.load_parameter_set(crafted, "case2_jacobi")
    # An SSP under an FMU's name is found by what it holds.
    disguised = copy_with(PER_SET, tmp_path / "disguised.ssp", {"resources/ArmPlant.fmu": packaged.SSP.read_bytes()})
    with pytest.raises(ValueError, match=r"component 'plant' \(source 'resources/ArmPlant\.fmu'\) is an SSP nested"):
        ssp.simulate(disguised)


def test_a_component_that_is_no_zip_is_refused_naming_it(tmp_path, nothing_runs):
    crafted = copy_with(PER_SET, tmp_path / "garbage.ssp", {"resources/ArmPlant.fmu": b"not a zip" * 100})
    with pytest.raises(ValueError, match=r"component 'plant' \(source 'resources/ArmPlant\.fmu'\) is not an FMU"):
        ssp.simulate(crafted)


# ------------------------------------------------------------------------------------------------
# Single FMUs, and what an SSD may not do
# ------------------------------------------------------------------------------------------------


def test_a_truncated_fmu_is_refused_naming_it_by_every_reader(tmp_path, nothing_runs):
    data = packaged.PLANT.read_bytes()
    torn = tmp_path / "ArmPlant.fmu"
    torn.write_bytes(data[: len(data) // 2])
    pattern = r"ArmPlant\.fmu: the FMU is not a zip archive .*: write it again"
    with pytest.raises(ValueError, match=pattern):
        master.closed_loop(plant_fmu=torn, stop_time=0.01)
    with pytest.raises(ValueError, match=pattern):
        master.Slave(torn, "torn")
    with pytest.raises(ValueError, match=pattern):
        ecos.simulate_fmu(torn, ["q[1]"])


def test_a_fifo_is_refused_at_once_not_read(tmp_path, nothing_runs):
    fifo = tmp_path / "ArmPlant.fmu"
    os.mkfifo(fifo)
    with pytest.raises(ValueError, match="the FMU is not a regular file"):
        master.closed_loop(plant_fmu=fifo, stop_time=0.01)
    assert stat.S_ISFIFO(fifo.stat().st_mode)


def test_a_zip_slip_member_of_an_fmu_is_refused_before_fmpy_unpacks_it(tmp_path, nothing_runs):
    crafted = small_fmu(tmp_path / "ArmPlant.fmu", extra=[("../../escaped", b"x")])
    with pytest.raises(ValueError, match=r"member '\.\./\.\./escaped' is refused"):
        master.closed_loop(plant_fmu=crafted, stop_time=0.01)


def test_an_external_entity_in_the_ssd_is_not_resolved(tmp_path):
    secret = tmp_path / "secret.txt"
    secret.write_text("the secret")

    def edit(text):
        head, _, body = text.partition("?>")
        doctype = f'<!DOCTYPE x [<!ENTITY leak SYSTEM "file://{secret}">]>'
        return head + "?>" + doctype + body.replace('name="ArmLoop"', 'name="ArmLoop&leak;"', 1)

    crafted = with_ssd(tmp_path, edit)
    try:
        system = ssp.read_system(crafted)
    except ValueError as e:  # refused is as good as unresolved
        assert "the secret" not in str(e)
        return
    assert "the secret" not in (system.name or "")
