"""Every URDF a user is likely to have (issue 17), through the packager and against pinocchio, with
ftc.studies.survey (python/ftc/studies/survey.py): all 69 files of example-robot-data and the robots among pybullet's
pybullet_data. For each file, the packager's defaults and every maximal serial chain from the root
(one per leaf) and the arm chains of robots on torsos and bases (survey.ARMS, with --base
and --tip): a chain the packager takes has pinocchio's M(q) and bias (the joints off it locked at
zero) within 1e-10; a chain it refuses is refused for a reason checked true on the file. Arms
from a torso and from another collection track a reference through their packaged FMUs within
1e-3 rad with the URDF's damping; where that damping acts faster than the sample period the
packager says so; an FMU of another URDF under the same name is not overwritten.

Every test here but the count of the collections runs the release packager (and the chain tool) of
scripts/test.sh's build, whole collections among them: the slow tier. A tool not built fails the
test with the command that builds it; no test builds one."""

import subprocess
from pathlib import Path

import pytest

from ftc.studies import survey
from packaged import CHECKOUT as ROOT

ERD_FOLDER, ERD_FILES = survey.collection("example-robot-data")
PYBULLET_FOLDER, PYBULLET_FILES = survey.collection("pybullet_data")


@pytest.fixture(scope="module")
def tools():
    try:
        survey.require_tools()
    except RuntimeError as e:
        pytest.fail(str(e))


def every_chain_is_packaged_right_or_refused_truly(folder: Path, file: str):
    urdf = folder / file
    try:
        tree = survey.Tree.of(urdf)
    except survey.ET.ParseError:
        # Not XML to Python either (pybullet's humanoid): the packager must refuse it, truly.
        out = survey.package(urdf, name="Survey")
        assert out.returncode != 0 and survey.truth(urdf, None, None, None, out.stderr), out.stderr
        return
    chains = [(None, None)] + (survey.chains_of(file, tree) if survey.pinocchio_loads(urdf).startswith("yes") else [])
    for base, tip in chains:
        c = survey.survey_chain(folder, file, tree, base, tip, track=False)
        if c.packaged:
            assert c.dynamics <= survey.RELATIVE, (file, c.label, c.dynamics)
        else:
            assert c.reason, f"{file} {c.label}: a refusal not checked true: {c.message}"
        print(f"{file} {c.label}: {'packages' if c.packaged else 'refused (' + c.reason + ')'}")


@pytest.mark.slow
@pytest.mark.parametrize("file", ERD_FILES)
def test_example_robot_data_chains_package_with_pinocchios_dynamics_or_are_refused_truly(tools, file):
    every_chain_is_packaged_right_or_refused_truly(ERD_FOLDER, file)


@pytest.mark.slow
@pytest.mark.parametrize("file", PYBULLET_FILES)
def test_pybullet_data_chains_package_with_pinocchios_dynamics_or_are_refused_truly(tools, file):
    every_chain_is_packaged_right_or_refused_truly(PYBULLET_FOLDER, file)


def test_the_collections_are_there():
    assert len(ERD_FILES) == 69
    assert len(PYBULLET_FILES) >= 15


# The plant integrates the URDF's damping and Coulomb friction exactly (the exponential step with
# stick-slip, src/core/integrator.rs), but the paper's law at the paper's gains does not reject
# them on these arms: with the plant's friction set to 0 they track within 1e-4 rad
# (results/robots_all.md). Strict: they must pass once the controller models the URDF's friction.
UNMODELLED_FRICTION = pytest.mark.xfail(
    strict=True, reason="the paper's law at its gains does not reject the URDF's damping and friction"
)

TRACKED = {
    "pr2-right-arm-from-torso": (ERD_FOLDER, "pr2_description/urdf/pr2.urdf", "torso_lift_link", "r_wrist_roll_link"),
    "franka-panda": (PYBULLET_FOLDER, "franka_panda/panda.urdf", None, "panda_link8"),
    "talos-left-arm-from-torso": pytest.param(
        (ERD_FOLDER, "talos_data/robots/talos_reduced.urdf", "torso_2_link", "arm_left_7_link"),
        marks=UNMODELLED_FRICTION,
    ),
    "baxter-left-arm-from-torso": pytest.param(
        (ERD_FOLDER, "baxter_description/urdf/baxter.urdf", "torso", "left_wrist"), marks=UNMODELLED_FRICTION
    ),
    "kuka-iiwa": pytest.param((PYBULLET_FOLDER, "kuka_iiwa/model.urdf", None, None), marks=UNMODELLED_FRICTION),
}


@pytest.mark.slow
@pytest.mark.parametrize("arm", TRACKED.values(), ids=TRACKED.keys())
def test_arms_on_torsos_and_from_pybullet_track_with_the_urdf_damping_and_the_papers_gains(tools, arm):
    folder, file, base, tip = arm
    case = f"{file} {base} -> {tip}"
    tree = survey.Tree.of(folder / file)
    c = survey.survey_chain(folder, file, tree, base, tip, track=True)
    assert c.packaged, c.message
    assert c.rmse is not None, c.note
    print(f"{case}: {len(c.joints)} joints, dynamics {c.dynamics:.1e}, RMSE {c.rmse:.2e}")
    assert c.dynamics <= survey.RELATIVE
    assert c.rmse <= survey.TRACKING_LIMIT, (case, c.rmse)


STIFF = {
    "tiago-arm-from-torso": (
        ERD_FOLDER,
        "tiago_description/robots/tiago.urdf",
        "torso_lift_link",
        "arm_tool_link",
        "arm_7_joint",
    ),
    "xarm6": (PYBULLET_FOLDER, "xarm/xarm6_robot.urdf", None, None, "joint6"),
}


@pytest.mark.slow
@pytest.mark.parametrize("case", STIFF)
def test_damping_faster_than_the_sample_period_is_noted_and_the_chain_tracks_without_it(tools, case):
    """TIAGo's wrist and the xArm 6 carry a URDF damping of 1 N.m.s/rad on links of a few 1e-4
    kg.m2: it acts within a fraction of the 1 ms sample period, which the packager says; the chain
    itself is right (pinocchio's dynamics, and tracking once the plant's friction is set to 0)."""
    folder, file, base, tip, joint = STIFF[case]
    out = survey.package(folder / file, base, tip, name="Stiff")
    assert out.returncode == 0, out.stderr
    assert "note: the URDF damping acts faster than the 1 ms sample period" in out.stdout and joint in out.stdout, (
        out.stdout
    )
    tree = survey.Tree.of(folder / file)
    c = survey.survey_chain(folder, file, tree, base, tip, track=False)
    rmse = survey.tracking(folder / file, tree, base, c.found[1], c.joints, friction=False)
    print(f"{case}: RMSE without the URDF friction {rmse:.2e}")
    assert c.dynamics <= survey.RELATIVE and rmse <= survey.TRACKING_LIMIT, (c.dynamics, rmse)


@pytest.mark.slow
def test_an_fmu_of_another_urdf_under_the_same_name_is_not_overwritten(tools):
    urdfs = ERD_FOLDER / "ur_description" / "urdf"
    name = "SurveyUr5"
    # Into the checkout's target/ by name (--out), wherever the packager is installed.
    target = ROOT / "target"
    fmus = [
        target / d / f"{name}{role}.fmu" for d in ("fmu", "fmu3", "fmu3/scalars") for role in ("Controller", "Plant")
    ]
    try:
        first = survey.package(urdfs / "ur5_robot.urdf", name=name, check=False, out=target)
        assert first.returncode == 0, first.stderr
        before = [f.read_bytes() for f in fmus]
        other = survey.package(urdfs / "ur5_gripper.urdf", name=name, check=False, out=target)
        assert other.returncode != 0
        assert "ur5_robot.urdf" in other.stderr and "ur5_gripper.urdf" in other.stderr and "--name" in other.stderr, (
            other.stderr
        )
        assert [f.read_bytes() for f in fmus] == before
        # The same file again (after an edit, say) replaces its own FMUs.
        again = survey.package(urdfs / "ur5_robot.urdf", name=name, check=False, out=target)
        assert again.returncode == 0, again.stderr
    finally:
        # And what the packager writes besides: the closed-loop FMUs and the Loop SSPs.
        for f in [*fmus, *target.glob(f"fmu*/**/{name}ClosedLoop.fmu"), *target.glob(f"ssp/{name}Loop*.ssp")]:
            f.unlink(missing_ok=True)


@pytest.mark.slow
def test_check_writes_nothing_and_says_what_chain_it_found(tools):
    out = survey.package(
        ERD_FOLDER / "tiago_description" / "robots" / "tiago.urdf", "torso_lift_link", "arm_tool_link", name="NoSuchFmu"
    )
    assert out.returncode == 0, out.stderr
    assert "chain torso_lift_link to arm_tool_link, 7 joints" in out.stdout, out.stdout
    assert "note: held at zero above the base torso_lift_link: torso_lift_joint" in out.stdout, out.stdout
    assert not list((ROOT / "target").glob("fmu*/**/NoSuchFmu*.fmu"))
    usage = subprocess.run([str(survey.tool("package")), "--check"], capture_output=True, text=True)
    assert usage.returncode != 0 and "go with --urdf FILE" in usage.stderr, usage.stderr
