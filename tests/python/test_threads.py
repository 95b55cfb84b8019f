"""Threads and determinism (issue 5). Calls from several Python threads at once on one shared Mechanism
give, bit for bit, the results of the same calls made one after the other; a stateful Articulation is
used one instance a thread. Every entry point that takes threads= gives the same bits whatever the count,
for sizes on and around the block (64) and per-thread (32768) boundaries of the batch kernels.

The expected values are the serial calls of the same functions: what is under test is that concurrency
and the thread count change nothing, not the numbers themselves (the other test files check those)."""

import random
from concurrent.futures import ThreadPoolExecutor

import asmkin
import asmkin.design
import numpy as np
import oracles
import pytest
from asmkin import Articulation, Cylinder, Joint, Mode

M = oracles.local_mechanism()  # the one Mechanism every thread shares
RANGES = M.joint_ranges()
ROLL = M.roll_limits
HYDRAULIC = M.replace(cylinder=asmkin.CylinderSpec(0.150, 0.053, 0.040, 0.022))  # a second shared one
BLOCK = 64  # detail::batch_block
PER_THREAD = 1 << 15  # detail::batch_min_per_thread: a batch runs on more threads from 2 x this


def inside(r, rng, n):
    return r.lo + rng.uniform(0.0, 1.0, n) * (r.hi - r.lo)


def joints(n, seed):
    rng = np.random.default_rng(seed)
    return (
        inside(RANGES.rear_pitch, rng, n),
        inside(RANGES.steer, rng, n),
        inside(ROLL, rng, n),
        inside(RANGES.front_pitch, rng, n),
    )


def poses(n, seed):
    return np.random.default_rng(seed).uniform(-2.0, 2.0, (n, 6))


def points(n, seed):
    return np.random.default_rng(seed).uniform(-1.0, 1.0, (n, 3))


def flat(value):
    """Every number in a result (arrays, named tuples, value types) as one list of byte strings and
    labels, so that two results compare bit for bit (NaN included)."""
    if isinstance(value, np.ndarray):
        return [str(value.dtype), value.shape, value.tobytes()]
    if isinstance(value, (np.floating, float)):
        return [np.float64(value).tobytes()]
    if isinstance(value, (bool, int, str, np.integer, np.bool_)) or value is None:
        return [repr(value)]
    if isinstance(value, (tuple, list)):
        return [len(value)] + [x for v in value for x in flat(v)]
    if isinstance(value, (asmkin.JointRanges,)):
        return flat((value.steer, value.rear_pitch, value.front_pitch))
    if isinstance(value, asmkin.JointRange):
        return flat((value.lo, value.hi, repr(value.lo_limit), repr(value.hi_limit)))
    if isinstance(value, asmkin.JointAngles):
        return flat((value.theta_r, value.phi, value.psi, value.theta_f))
    if isinstance(value, asmkin.WorkspaceBounds):
        return flat((value.min, value.max, value.count))
    if isinstance(value, asmkin.WorkspaceVoxels):
        return flat((value.occupancy(), value.origin, value.resolution, value.bounds))
    if isinstance(value, asmkin.MotionResult):
        return flat((value.joints, value.cylinder_lengths, [repr(s) for s in value.stops], value.oil_volumes))
    if hasattr(value, "points") and hasattr(value, "joints"):  # asmkin.Workspace
        return flat((value.points, value.joints, value.poses, value.shape))
    if hasattr(value, "dimensions") and hasattr(value, "joint"):  # asmkin.design.ToleranceResult
        return flat([value.dimensions] + [tuple(value.joint(j)) for j in ("steer", "rear_pitch", "front_pitch")])
    if hasattr(value, "values"):  # asmkin.design.RangeSensitivity
        return flat(value.values)
    raise TypeError(f"flat: no rule for {type(value).__name__}")


# ---- the work: each job is a function of its seed alone ------------------------------------------------


def kinematics(seed):
    n = 200 + seed % 150  # ragged sizes around the 64 blocks
    q, pose, p = joints(n, seed), poses(n, seed), points(n, seed)
    lengths = M.cylinder_lengths(q[0], q[1], q[3])
    return (
        M.forward(*q, rear_pose=pose, threads=1),
        M.forward(*q),
        M.frames(*q, rear_pose=pose),
        M.front_center(*q, threads=1),
        M.point_in_rear(p, *q),
        M.point_in_world(p, *q, rear_pose=pose, threads=1),
        lengths,
        M.joint_angles(lengths.steer_right, lengths.steer_left, lengths.rear_pitch, lengths.front_pitch),
        M.joint_angles(steer_left=lengths.steer_left),
        M.joint_ranges(),
        [M.linkage(c).angle(M.linkage(c).neutral_length()) for c in Cylinder.__members__.values()],
    )


def workspace(seed):
    n = 3 + seed % 4
    return (
        M.workspace(
            n,
            n + 1,
            n + 2,
            n_roll=2,
            by="angle" if seed % 2 else "cylinder",
            threads=1 + seed % 2,
            poses=True,
            progress=False,
        ),
        M.workspace_bounds(n + 5, n + 6, n + 7, n_roll=3, threads=1, progress=False),
        M.workspace_voxels(0.05, n + 5, n + 6, n + 7, threads=1 + seed % 3, progress=False),
    )


def transmission(seed):
    rng = np.random.default_rng(seed)
    out = []
    for c, r in (
        (Cylinder.steer_right, RANGES.steer),
        (Cylinder.steer_left, RANGES.steer),
        (Cylinder.rear_pitch, RANGES.rear_pitch),
        (Cylinder.front_pitch, RANGES.front_pitch),
    ):
        t = r.lo + (0.05 + 0.9 * rng.uniform(0, 1, 50)) * (r.hi - r.lo)  # off the range ends (dead centres)
        rate, force = rng.uniform(-1, 1, 50), rng.uniform(-5e4, 5e4, 50)
        speed = asmkin.cylinder_speed(HYDRAULIC, c, t, rate)
        out += [speed, asmkin.joint_rate(HYDRAULIC, c, t, speed), asmkin.joint_torque(HYDRAULIC, c, t, force)]
    phi = inside(RANGES.steer, rng, 50)
    out.append(asmkin.steer_torque(HYDRAULIC, phi, 1e4, -1e4))
    out.append(asmkin.pressure_torque(HYDRAULIC, Joint.front_pitch, inside(RANGES.front_pitch, rng, 50), 1e7, -1))
    out.append(asmkin.displaced_volume(HYDRAULIC.cylinder, rng.uniform(-0.05, 0.05, 50)))
    out.append(asmkin.cylinder_force(HYDRAULIC.cylinder, 1e7, rng.uniform(0, 1e7, 50)))
    return tuple(out)


def articulation(seed):
    """A stateful Articulation, one a job (a shared one would interleave the jobs' motions)."""
    rng = random.Random(seed)
    a = Articulation(M, Mode.float)
    results = []
    for _ in range(20):
        a.mode = Mode.float
        results.append(
            a.impose(
                theta_r=rng.uniform(-1, 1), phi=rng.uniform(-1, 1), psi=rng.uniform(-1, 1), theta_f=rng.uniform(-1, 1)
            )
        )
        a.mode = Mode.active
        results.append(a.command(phi=RANGES.steer.lo + rng.random() * (RANGES.steer.hi - RANGES.steer.lo)))
    return results, a.joints


def inverse_kinematics(seed):
    q = joints(6, seed)
    yaw, pitch, roll = np.random.default_rng(seed).uniform(-0.2, 0.2, (3, 6))
    return (
        M.orientation_ik(yaw=yaw, pitch=pitch, roll=roll, unreachable="nearest"),
        M.position_ik(M.front_center(*q)[:3], unreachable="nearest"),
    )


def vehicle(seed):
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 5.0, 40)
    phi = RANGES.steer.lo * 0.9 + (RANGES.steer.hi - RANGES.steer.lo) * 0.9 * rng.uniform(0, 1, 40)
    return (
        M.turning_radius(phi),
        M.articulated_path(t, phi, 1.5, substeps=4),
        M.nose_rise(21 + seed % 10, theta_r=0.01 * (seed % 5)),
    )


def design(seed):
    return (
        asmkin.design.monte_carlo_ranges(M, 2e-4, samples=150 + seed % 50, seed=seed, threads=1),
        asmkin.design.range_sensitivity(M),
        asmkin.design.perturbed_pin_dimensions(asmkin.design.pin_dimensions(M), 1e-4, seed=seed, sample=seed),
    )


JOBS = [kinematics, workspace, transmission, articulation, inverse_kinematics, vehicle, design]


@pytest.mark.parametrize("workers", [4, 8])
def test_concurrent_calls_on_one_mechanism_equal_serial_calls(workers):
    tasks = [(job, seed) for job in JOBS for seed in range(6)]
    expected = {(job.__name__, seed): flat(job(seed)) for job, seed in tasks}
    order = tasks * 3
    random.Random(workers).shuffle(order)
    with ThreadPoolExecutor(max_workers=workers) as pool:
        got = list(pool.map(lambda t: ((t[0].__name__, t[1]), flat(t[0](t[1]))), order))
    assert len(got) == len(order)
    for key, value in got:
        assert value == expected[key], key


def test_the_shared_mechanism_is_unchanged_by_concurrent_use():
    before = (repr(M), flat(M.joint_ranges()))
    with ThreadPoolExecutor(max_workers=4) as pool:
        list(pool.map(kinematics, range(16)))
    assert (repr(M), flat(M.joint_ranges())) == before
    assert oracles.local_mechanism() == M


# ---- threads=: the same bits for any count -------------------------------------------------------------

THREADS = [1, 2, 3, 7, 16]
# On and around the block and per-thread boundaries, and a few random sizes between them.
SIZES = sorted(
    {
        1,
        BLOCK - 1,
        BLOCK,
        BLOCK + 1,
        2 * BLOCK + 1,
        2 * PER_THREAD - 1,
        2 * PER_THREAD,
        2 * PER_THREAD + 1,
        3 * PER_THREAD + BLOCK - 1,
        7 * PER_THREAD + 5,
    }
    | set(random.Random(5).sample(range(2, 4 * PER_THREAD), 2))
)


def batch_calls(n, threads):
    q, pose, p = joints(n, n), poses(n, n + 1), points(n, n + 2)
    return (
        M.forward(*q, rear_pose=pose, threads=threads),
        M.forward(*q, threads=threads),
        M.front_center(*q, threads=threads),
        M.point_in_rear(p, *q, threads=threads),
        M.point_in_world(p, *q, rear_pose=pose, threads=threads),
        M.point_in_world(p, *q, threads=threads),
        M.point_in_world(p[0], *q, rear_pose=pose[0], threads=threads),  # a broadcast point and pose
    )


@pytest.mark.parametrize("n", SIZES)
def test_batch_calls_are_the_same_bits_for_any_thread_count(n):
    expected = flat(batch_calls(n, 1))
    for threads in [*THREADS[1:], None]:
        assert flat(batch_calls(n, threads)) == expected, threads


def test_out_and_threads_together_are_the_same_bits():
    n = 2 * PER_THREAD + 3
    q = joints(n, 11)
    expected = M.forward(*q, threads=1)
    for threads in THREADS:
        out = np.full((n, 4, 4), np.nan)
        assert M.forward(*q, out=out, threads=threads) is out
        assert out.tobytes() == expected.tobytes(), threads


@pytest.mark.parametrize(
    "grid",
    [
        dict(n_steer=1, n_rear=1, n_front=1),
        dict(n_steer=7, n_rear=5, n_front=3, n_roll=2),
        dict(n_steer=13, n_rear=17, n_front=11, n_roll=3, by="angle"),
        dict(n_steer=2, n_rear=3, n_front=65, n_roll=1),
    ],
)
def test_workspace_calls_are_the_same_bits_for_any_thread_count(grid):
    def calls(threads):
        return (
            M.workspace(**grid, threads=threads, poses=True, progress=False),
            M.workspace_bounds(**grid, threads=threads, progress=False),
            M.workspace_voxels(0.02, **grid, threads=threads, progress=False),
        )

    expected = flat(calls(1))
    for threads in [*THREADS[1:], None]:
        assert flat(calls(threads)) == expected, threads


@pytest.mark.parametrize("samples", [1, 2, 63, 64, 65, 1001])
def test_monte_carlo_is_the_same_bits_for_any_thread_count(samples):
    def call(threads):
        return asmkin.design.monte_carlo_ranges(
            M, 3e-4, distribution="normal", samples=samples, seed=7, threads=threads
        )

    expected = flat(call(1))
    for threads in [*THREADS[1:], None]:
        assert flat(call(threads)) == expected, threads


def test_concurrent_threaded_calls_equal_serial_calls():
    """Python threads each asking for C++ threads: the two levels of parallelism do not interfere."""
    n = 2 * PER_THREAD + BLOCK + 1
    expected = flat(batch_calls(n, 1))
    with ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(lambda t: flat(batch_calls(n, t)), [2, 3, 7, 16]))
    assert all(r == expected for r in results)
