"""workspace.hpp through Python (section 5, Fig. 11): Mechanism.workspace, workspace_bounds and
workspace_voxels, the Workspace export, progress and errors.

Expected values never come from the code under test: grid points are checked against the scalar closed
form m.front_center (itself tested against the printed 4x4 product) and the printed matrices of
oracles.py, bounds and voxels against brute force over the materialised points, the roll axis against
numpy.linspace. What workspace.hpp computes alone (the other axes, bounds and voxels of other grids and
designs, thread counts, the progress fractions, Fig. 11's symmetry) is tested in tests/cpp/test_workspace.cpp;
the errors of the workspace rows of docs/errors.md in test_errors_table.py.
"""

import re
import subprocess
import sys
import textwrap
from pathlib import Path

import asmkin
import numpy as np
import oracles
import pytest
from hypothesis import given
from hypothesis import strategies as st
from oracles import paper_frames

M = oracles.local_mechanism()
ROLL = M.roll_limits
CHAIN = oracles.LOCAL_CHAIN
BYS = ["angle", "cylinder"]
JOINT_NAMES = ["theta_r", "phi", "psi", "theta_f"]

# The three entry points with the same grid arguments.
CALLS = {
    "workspace": lambda m, **kw: m.workspace(**kw),
    "workspace_bounds": lambda m, **kw: m.workspace_bounds(**kw),
    "workspace_voxels": lambda m, **kw: m.workspace_voxels(0.05, **kw),
}


def grid_kw(ns, nr, nf, np_=1, **extra):
    return dict(n_steer=ns, n_rear=nr, n_front=nf, n_roll=np_, **extra)


def expected_points(m, w):
    """O5 at every grid node from the scalar closed form (broadcast over the axes, ij order)."""
    ax = w.axes
    TR, PH, PS, TF = np.meshgrid(ax["theta_r"], ax["phi"], ax["psi"], ax["theta_f"], indexing="ij")
    return m.front_center(TR, PH, PS, TF)  # limits="raise": every sample lies in the ranges


def voxel_indices(points, origin, resolution, shape):
    """The voxel of every point, as the documented [i, i+1) cells (upper face in the last voxel)."""
    idx = np.floor((points - origin) / resolution).astype(np.int64)
    return np.minimum(idx, np.asarray(shape, np.int64) - 1)


# --------------------------------------------------------------------------------------------------
# Axes


@pytest.mark.parametrize("by", BYS)
def test_one_sample_everywhere_is_the_neutral_position(by):
    w = M.workspace(1, 1, 1, n_roll=1, by=by, poses=True)
    assert w.shape == (1, 1, 1, 1) and len(w) == 1
    assert w.joints.tolist() == [[0.0, 0.0, 0.0, 0.0]]
    l1, l2, l3, l4 = CHAIN
    np.testing.assert_allclose(w.points, [[l1 + l2 + l3 + l4, 0.0, 0.0]], rtol=0, atol=1e-15)
    np.testing.assert_allclose(w.poses[0], paper_frames(CHAIN, (0, 0, 0, 0))[4], rtol=0, atol=1e-15)


@pytest.mark.parametrize("by", BYS)
def test_roll_axis(by):
    for n in (2, 3, 6):
        psi = M.workspace(1, 1, 1, n_roll=n, by=by, joints=False).axes["psi"]
        assert psi[0] == ROLL.lo and psi[-1] == ROLL.hi
        np.testing.assert_allclose(psi, np.linspace(ROLL.lo, ROLL.hi, n), rtol=0, atol=1e-15)
        psi = M.workspace(1, 1, 1, n_roll=n, by=by, roll=(-0.3, 0.1), joints=False).axes["psi"]
        assert psi[0] == -0.3 and psi[-1] == 0.1
        np.testing.assert_allclose(psi, np.linspace(-0.3, 0.1, n), rtol=0, atol=1e-15)
    assert M.workspace(1, 1, 1, by=by).axes["psi"].tolist() == [0.0]
    assert M.workspace(1, 1, 1, by=by, roll=(0.1, 0.3)).axes["psi"].tolist() == [pytest.approx(0.2, abs=1e-16)]
    assert M.workspace(1, 1, 1, by=by, roll=np.array([-0.4, 0.0])).axes["psi"].tolist() == [-0.2]


# --------------------------------------------------------------------------------------------------
# Layout: points, joints, poses


@pytest.mark.parametrize("by", BYS)
@pytest.mark.parametrize("grid", [(5, 3, 4, 2), (1, 4, 7, 3), (6, 1, 1, 5), (2, 2, 2, 2)])
def test_layout_points_joints_poses(by, grid):
    ns, nr, nf, np_ = grid
    w = M.workspace(**grid_kw(*grid, by=by), poses=True)
    assert w.shape == (nr, ns, np_, nf)
    n = nr * ns * np_ * nf
    assert len(w) == n and w.points.shape == (n, 3) and w.joints.shape == (n, 4) and w.poses.shape == (n, 4, 4)
    assert w.points.dtype == w.joints.dtype == w.poses.dtype == np.float64
    ax = w.axes
    assert [len(ax[k]) for k in JOINT_NAMES] == [nr, ns, np_, nf]
    assert all(ax[k].dtype == np.float64 for k in JOINT_NAMES)
    grid_joints = np.stack(np.meshgrid(*(ax[k] for k in JOINT_NAMES), indexing="ij"), axis=-1)
    assert np.array_equal(w.joints.reshape(*w.shape, 4), grid_joints)
    np.testing.assert_allclose(w.points.reshape(*w.shape, 3), expected_points(M, w), rtol=0, atol=1e-12)
    # A few nodes by explicit index against the printed product of eqs. (2)-(5).
    rng = np.random.default_rng(sum(grid))
    cube = w.points.reshape(*w.shape, 3)
    for _ in range(5):
        i_r, i_s, i_p, i_f = (int(rng.integers(k)) for k in w.shape)
        q = (ax["theta_r"][i_r], ax["phi"][i_s], ax["psi"][i_p], ax["theta_f"][i_f])
        np.testing.assert_allclose(cube[i_r, i_s, i_p, i_f], paper_frames(CHAIN, q)[4][:3, 3], rtol=0, atol=1e-12)
        assert w.joints[((i_r * ns + i_s) * np_ + i_p) * nf + i_f].tolist() == list(q)
    # Poses: 1T5, the forward transform with the rear unit at the origin.
    np.testing.assert_allclose(w.poses, M.forward(*w.joints.T), rtol=0, atol=1e-12)
    assert np.array_equal(w.poses[:, :3, 3], w.points)
    assert np.array_equal(w.poses[:, 3], np.tile([0.0, 0.0, 0.0, 1.0], (n, 1)))


def test_optional_outputs():
    w = M.workspace(3, 2, 2)
    assert w.joints is not None and w.poses is None
    w = M.workspace(3, 2, 2, joints=False, poses=True)
    assert w.joints is None and w.poses.shape == (12, 4, 4)
    assert np.array_equal(w.points, M.workspace(3, 2, 2).points)


# --------------------------------------------------------------------------------------------------
# out=


def test_out_is_written_and_returned():
    kw = grid_kw(5, 4, 3, 2)
    n = 5 * 4 * 3 * 2
    out = np.full((n, 3), np.nan)
    w = M.workspace(**kw, out=out)
    assert w.points is out
    assert np.array_equal(out, M.workspace(**kw).points)
    w2 = M.workspace(**kw, out=out, joints=False, threads=2)  # reusing the same array
    assert w2.points is out and w2.joints is None


def _bad_outs(n):
    read_only = np.zeros((n, 3))
    read_only.flags.writeable = False
    return {
        "wide": np.zeros((n, 4)),
        "long": np.zeros((n + 1, 3)),
        "flat": np.zeros(3 * n),
        "3d": np.zeros((n, 3, 1)),
        "float32": np.zeros((n, 3), np.float32),
        "int64": np.zeros((n, 3), np.int64),
        "fortran": np.zeros((n, 3), order="F"),
        "strided": np.zeros((2 * n, 3))[::2],
        "read_only": read_only,
        "list": [[0.0] * 3] * n,
    }


@pytest.mark.parametrize("kind", list(_bad_outs(1)))
def test_bad_out_names_out(kind):
    n = 3 * 2 * 2
    out = _bad_outs(n)[kind]
    before = np.array(out, copy=True)
    with pytest.raises((ValueError, TypeError), match=r"\bout\b"):
        M.workspace(3, 2, 2, out=out)
    assert np.array_equal(np.asarray(out), before)  # untouched


# --------------------------------------------------------------------------------------------------
# Bad input


def test_threads_upper_limit_accepted():
    assert np.array_equal(M.workspace(2, 2, 2, threads=1024).points, M.workspace(2, 2, 2, threads=1).points)


@pytest.mark.parametrize("extra", [{}, {"poses": True}, {"joints": False}])
def test_grid_too_large_for_memory_raises_memory_error(extra):
    # 2**48 points: no machine holds them; nothing is allocated.
    with pytest.raises(asmkin.WorkspaceTooLargeError, match="workspace_voxels") as info:
        M.workspace(2**16, 2**16, 2**16, **extra)
    assert isinstance(info.value, MemoryError)
    assert issubclass(asmkin.WorkspaceTooLargeError, MemoryError)


def test_grid_too_large_with_out_still_checks_the_joints():
    with pytest.raises(asmkin.WorkspaceTooLargeError):
        M.workspace(2**16, 2**16, 2**16, out=np.zeros((1, 3)))


# --------------------------------------------------------------------------------------------------
# Bounds: exactly the extremes of the materialised points


@st.composite
def small_grids(draw):
    ns, nr, np_ = (draw(st.integers(1, 6)) for _ in range(3))
    nf = draw(st.one_of(st.integers(1, 8), st.integers(9, 1500)))
    lo = draw(st.floats(ROLL.lo, ROLL.hi))
    hi = draw(st.floats(lo, ROLL.hi))
    roll = draw(st.sampled_from([None, (lo, hi)]))
    return grid_kw(ns, nr, nf, np_, by=draw(st.sampled_from(BYS)), roll=roll)


@given(small_grids())
def test_bounds_property(kw):
    p = M.workspace(**kw, joints=False).points
    b = M.workspace_bounds(**kw, threads=2)
    assert np.array_equal(b.min, p.min(axis=0)) and np.array_equal(b.max, p.max(axis=0))
    assert np.array_equal(b.extent, p.max(axis=0) - p.min(axis=0)) and b.count == len(p)


# --------------------------------------------------------------------------------------------------
# Voxels: exactly the cells of the materialised points


def check_voxels(m, kw, resolution):
    p = m.workspace(**kw, joints=False).points
    v = m.workspace_voxels(resolution, **kw)
    lo, hi = p.min(axis=0), p.max(axis=0)
    assert v.resolution == resolution
    assert np.array_equal(v.origin, lo)
    assert np.array_equal(v.bounds.min, lo) and np.array_equal(v.bounds.max, hi) and v.bounds.count == len(p)
    shape = tuple(int(s) for s in np.floor((hi - lo) / resolution) + 1)
    assert tuple(v.shape) == shape
    expected = np.zeros(shape, dtype=bool)
    expected[tuple(voxel_indices(p, lo, resolution, shape).T)] = True
    occupancy = v.occupancy()
    assert occupancy.dtype == np.bool_ and occupancy.shape == shape
    assert np.array_equal(occupancy, expected), np.argwhere(occupancy != expected)[:5]
    count = int(expected.sum())
    assert v.occupied_count == count
    assert v.occupied_volume == pytest.approx(count * resolution**3, rel=1e-12)
    centers = v.centers()
    assert centers.dtype == np.float64 and centers.shape == (count, 3)
    assert np.all(centers >= lo - resolution) and np.all(centers <= hi + resolution)
    np.testing.assert_allclose(centers, lo + (np.argwhere(expected) + 0.5) * resolution, rtol=0, atol=1e-12)
    return v


@pytest.mark.parametrize("by", BYS)
@pytest.mark.parametrize(
    "grid, resolution",
    [
        ((9, 7, 11, 5), 0.02),
        ((9, 7, 11, 5), 0.003),
        ((21, 21, 21, 1), 0.01),
        ((3, 3, 3, 3), 1.0),
        ((1, 1, 1, 1), 0.01),
        ((2, 1, 3000, 2), 0.001),
        ((6, 5, 4, 3), 0.1),
        ((4, 4, 4, 4), 0.05),
    ],
)
def test_voxels_match_materialised_points(by, grid, resolution):
    check_voxels(M, grid_kw(*grid, by=by), resolution)


# --------------------------------------------------------------------------------------------------
# Progress

LONG = grid_kw(2000, 2000, 2, 50)  # 4e8 samples streamed: seconds of work, cancelled in a fraction of one


@pytest.mark.parametrize("call", ["workspace_bounds", "workspace_voxels"])
def test_progress_false_cancels_a_long_call(call):
    seen = []

    def stop(f):
        seen.append(f)
        return False

    with pytest.raises(asmkin.WorkspaceCancelled):
        CALLS[call](M, **LONG, progress=stop)
    assert issubclass(asmkin.WorkspaceCancelled, RuntimeError)
    assert len(seen) >= 1


@pytest.mark.parametrize("call", CALLS)
def test_progress_none_or_true_continues(call):
    CALLS[call](M, **grid_kw(4, 4, 4), progress=lambda f: None)
    CALLS[call](M, **grid_kw(4, 4, 4), progress=lambda f: True)


def test_progress_exception_in_a_long_call_propagates():
    # In a subprocess: an exception raised by the callback while the workers run must reach the caller,
    # not terminate the interpreter.
    code = textwrap.dedent(f"""
        import sys
        sys.path.insert(0, {str(Path(__file__).resolve().parent)!r})
        import oracles
        m = oracles.local_mechanism()
        def boom(f):
            raise ZeroDivisionError("boom")
        try:
            m.workspace_bounds(**{LONG!r}, progress=boom)
        except ZeroDivisionError:
            print("propagated")
        """)
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "propagated" in proc.stdout


@pytest.mark.parametrize("call", CALLS)
def test_progress_false_prints_nothing(call, capsys):
    CALLS[call](M, **grid_kw(8, 8, 8, 2), progress=False)
    CALLS[call](M, **grid_kw(8, 8, 8, 2))  # None: a small grid shows no bar
    captured = capsys.readouterr()
    assert captured.err == "" and captured.out == ""


@pytest.mark.parametrize("call", CALLS)
def test_progress_true_draws_a_tqdm_bar_on_stderr(call, capsys):
    CALLS[call](M, **grid_kw(8, 8, 8, 2), progress=True)
    captured = capsys.readouterr()
    assert captured.out == ""
    # tqdm's text bar (tqdm.auto outside Jupyter): the label, and 8·8·8·2 = 1024 samples of 1024 done.
    assert f"{call}: 100%" in captured.err and "1.02k/1.02k [" in captured.err
    assert captured.err.endswith("\n")  # closed


# In a subprocess, standard error a pipe (not a terminal): progress=None draws a bar above 5·10⁷ samples only
# when a Jupyter kernel runs the code, here ipykernel's modules faked as the check sees them; tqdm is imported
# only for a bar.
KERNEL = """
import sys, types
import oracles
m = oracles.local_mechanism()
if {fake}:
    sys.modules["ipykernel"] = types.ModuleType("ipykernel")
    ipython = types.ModuleType("IPython")
    ipython.get_ipython = lambda: types.SimpleNamespace(kernel=object())
    sys.modules["IPython"] = ipython
m.workspace_bounds(n_steer=500, n_rear=500, n_front={n_front}, n_roll=1)
print("tqdm" in sys.modules)
"""


@pytest.mark.parametrize(
    ("fake", "n_front", "bar"),
    [(True, 200, True), (True, 199, False), (False, 200, False)],  # 500·500·200 = 5·10⁷ samples, the threshold
)
def test_progress_none_draws_a_bar_for_a_large_grid_in_jupyter(fake, n_front, bar):
    code = f"import sys; sys.path.insert(0, {str(Path(__file__).resolve().parent)!r})" + KERNEL.format(
        fake=fake, n_front=n_front
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert proc.stdout.strip() == str(bar)
    assert ("workspace_bounds: 100%" in proc.stderr) is bar, proc.stderr[-2000:]


# --------------------------------------------------------------------------------------------------
# Export


@pytest.fixture(scope="module")
def small_ws():
    return M.workspace(**grid_kw(5, 3, 4, 3), poses=True)


def test_to_csv_round_trips(small_ws, tmp_path):
    path = small_ws.to_csv(tmp_path / "w.csv")
    assert Path(path) == tmp_path / "w.csv"
    header = Path(path).read_text().splitlines()[0]
    assert header == "x,y,z,theta_r,phi,psi,theta_f"
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    assert data.shape == (len(small_ws), 7)
    assert np.array_equal(data[:, :3], small_ws.points) and np.array_equal(data[:, 3:], small_ws.joints)
    named = np.genfromtxt(path, delimiter=",", names=True)
    assert named.dtype.names == ("x", "y", "z", "theta_r", "phi", "psi", "theta_f")
    assert np.array_equal(named["phi"], small_ws.joints[:, 1])
    # Without joints: the coordinates only.
    w = M.workspace(**grid_kw(3, 2, 2), joints=False)
    path = w.to_csv(str(tmp_path / "p.csv"))
    assert Path(path).read_text().splitlines()[0] == "x,y,z"
    assert np.array_equal(np.loadtxt(path, delimiter=",", skiprows=1), w.points)


def test_to_npz_round_trips(small_ws, tmp_path):
    path = small_ws.to_npz(tmp_path / "w.npz")
    with np.load(path) as f:
        assert np.array_equal(f["points"], small_ws.points)
        assert np.array_equal(f["joints"], small_ws.joints)
        assert np.array_equal(f["poses"], small_ws.poses)
        assert tuple(f["shape"]) == small_ws.shape
        for k in JOINT_NAMES:
            assert np.array_equal(f[f"axis_{k}"], small_ws.axes[k])
    w = M.workspace(**grid_kw(3, 2, 2), joints=False)
    with np.load(w.to_npz(tmp_path / "p.npz")) as f:
        assert "joints" not in f.files and "poses" not in f.files
        assert np.array_equal(f["points"], w.points)


def read_ply(path):
    data = Path(path).read_bytes()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    lines = data[:end].decode("ascii").splitlines()
    assert lines[0] == "ply" and lines[1] == "format binary_little_endian 1.0" and lines[-1] == "end_header"
    (count,) = [int(line.split()[2]) for line in lines if line.startswith("element vertex ")]
    props = [line.split() for line in lines if line.startswith("property ")]
    assert all(p[1] == "float" for p in props)
    dtype = np.dtype([(p[2], "<f4") for p in props])
    body = data[end:]
    assert len(body) == count * dtype.itemsize
    return np.frombuffer(body, dtype=dtype), count


def test_to_ply_round_trips(small_ws, tmp_path):
    vertices, count = read_ply(small_ws.to_ply(tmp_path / "w.ply"))
    assert count == len(small_ws)
    assert vertices.dtype.names == ("x", "y", "z", "theta_r", "phi", "psi", "theta_f")
    xyz = np.stack([vertices[a] for a in "xyz"], axis=1).astype(np.float64)
    np.testing.assert_allclose(xyz, small_ws.points, rtol=2.0**-24, atol=0)
    assert np.array_equal(xyz, small_ws.points.astype(np.float32))
    for i, k in enumerate(JOINT_NAMES):
        np.testing.assert_allclose(vertices[k], small_ws.joints[:, i], rtol=2.0**-24, atol=1e-45)
    w = M.workspace(**grid_kw(3, 2, 2), joints=False)
    vertices, count = read_ply(w.to_ply(tmp_path / "p.ply"))
    assert count == 12 and vertices.dtype.names == ("x", "y", "z")


# --------------------------------------------------------------------------------------------------
# The paper's Fig. 11 statements on the data


@pytest.mark.parametrize("by", BYS)
def test_reference_depression_exceeds_elevation(reference, by):
    p = reference.workspace(**grid_kw(11, 21, 21, 5, by=by), joints=False).points
    x0 = reference.chain.l1  # the rear pitch axis
    depression = np.max(np.arctan2(-p[:, 2], p[:, 0] - x0))
    elevation = np.max(np.arctan2(p[:, 2], p[:, 0] - x0))
    assert depression > elevation > 0
    b = reference.workspace_bounds(**grid_kw(11, 21, 21, 5, by=by))
    assert -b.min[2] > b.max[2] > 0  # the front unit reaches further down than up


def test_repr():
    w = M.workspace(3, 2, 2)
    assert re.search(r"12 points", repr(w))
    assert "WorkspaceBounds(" in repr(M.workspace_bounds(3, 2, 2))
    assert "WorkspaceVoxels(" in repr(M.workspace_voxels(0.05, 3, 2, 2))
