"""The Python layers run one way: ``asmkin._core`` imports nothing from the package, ``import asmkin`` loads
neither matplotlib nor the CLI, ``reproduce`` or ``plotting``, and the result types of the compiled calls are
real named tuples defined in ``_core`` (docs/architecture.md)."""

import pickle
import subprocess
import sys
import textwrap
from pathlib import Path

import asmkin
import numpy as np
import pytest
from asmkin import _core

SRC = Path(__file__).resolve().parents[2] / "python" / "src"


def run_python(code):
    proc = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return proc.stdout


def test_the_bindings_import_nothing_from_the_package():
    sources = sorted(SRC.glob("*.[ch]pp"))
    assert sources
    hits = [
        f"{p.name}:{i}"
        for p in sources
        for i, line in enumerate(p.read_text().splitlines(), 1)
        if 'import("asmkin' in line
    ]
    assert hits == []


def test_core_alone_serves_every_result_returning_call():
    # _core loaded from its file with every other asmkin module blocked: each call below returns (or raises)
    # only what _core defines. A pickle round trip is left out: unpickling imports the package `asmkin`.
    out = run_python(
        """
        import importlib.abc, importlib.util, sys, tempfile
        from pathlib import Path

        class Block(importlib.abc.MetaPathFinder):
            def find_spec(self, name, path=None, target=None):
                if (name == "asmkin" or name.startswith("asmkin.")) and name != "asmkin._core":
                    raise ImportError("blocked: " + name)
                return None

        package = Path(importlib.util.find_spec("asmkin").submodule_search_locations[0])
        (so,) = [p for p in package.iterdir() if p.name.startswith("_core.") and p.suffix in (".so", ".pyd")]
        sys.meta_path.insert(0, Block())
        spec = importlib.util.spec_from_file_location("asmkin._core", so)
        core = importlib.util.module_from_spec(spec)
        sys.modules["asmkin._core"] = core
        spec.loader.exec_module(core)

        m = core.Mechanism.reference()
        md = m.replace(cylinder=core.CylinderSpec(0.150, 0.053, 0.040, 0.020))
        results = [
            m.cylinder_lengths(0.1, 0.1, 0.1),
            m.joint_angles(*m.cylinder_lengths(0.1, 0.1, 0.1)),
            m.orientation_ik(pitch=0.3),
            m.position_ik(m.front_center(0.1, 0.1, 0.1, 0.1)),
            m.turning_radius(0.2),
            m.min_turning_radius(),
            m.articulated_path([0.0, 1.0, 2.0], [0.0, 0.1, 0.2]),
            m.nose_rise(5),
            core.displaced_volume(md.cylinder, 0.01),
        ]
        a = core.Articulation(md, core.Mode.active)
        motion = a.command(theta_f=0.1)
        results += [motion.cylinder_lengths, motion.oil_volumes, a.cylinder_lengths]
        w = m.workspace(3, 2, 2, progress=True)
        with tempfile.TemporaryDirectory() as d:
            paths = [w.to_csv(Path(d) / "w.csv"), w.to_npz(Path(d) / "w.npz"), w.to_ply(Path(d) / "w.ply")]
            assert all(p.stat().st_size > 0 for p in paths)
        results += [w, m.workspace_bounds(3, 2, 2), m.workspace_voxels(0.05, 3, 2, 2)]
        try:
            m.orientation_ik(pitch=3.0)
        except core.UnreachableError as e:
            results.append(e.nearest)
        try:
            core.Articulation(m).command(phi=0.1)
        except core.ModeError as e:
            results.append(e.mode)
        assert results[-1] == core.Mode.lock
        for r in results:
            assert type(r).__module__ == "asmkin._core", type(r)
            assert getattr(core, type(r).__qualname__) is type(r)
        assert float(results[8].net) > 0
        print(sorted(n for n in sys.modules if n.startswith("asmkin") and not n.startswith("asmkin._core.")))
        """
    )
    assert out.strip() == "['asmkin._core']"  # and its own submodules, asmkin._core.paper


def test_import_asmkin_loads_no_matplotlib_cli_reproduce_or_plotting():
    out = run_python(
        """
        import sys
        import asmkin
        print(sorted(n for n in ("matplotlib", "tqdm", "ipywidgets", "asmkin.cli", "asmkin.reproduce", "asmkin.plotting",
                                 "asmkin.transmission_plot", "asmkin.widgets") if n in sys.modules))
        import asmkin.cli, asmkin.reproduce
        print("matplotlib" in sys.modules)  # nor do the CLI and reproduce: only plotting needs it
        print(asmkin.plotting.__name__, asmkin.reproduce.__name__, asmkin.cli.__name__, asmkin.workspace.__name__)
        """
    )
    assert out.splitlines() == ["[]", "False", "asmkin.plotting asmkin.reproduce asmkin.cli asmkin.workspace"]


def test_an_unknown_attribute_is_still_an_attribute_error():
    with pytest.raises(AttributeError, match="has no attribute 'nothing'"):
        asmkin.nothing  # noqa: B018


def test_plotting_and_reproduce_take_the_paper_numbers_from_paper():
    from asmkin import paper, plotting, reproduce

    assert reproduce.PAPER_RANGES is paper.PAPER_RANGES and plotting.PAPER_RANGES is paper.PAPER_RANGES
    assert plotting.PAPER_MIN_STEER == paper.PAPER_MIN_STEER == 0.40
    assert [(p.joint, p.lo, p.hi) for p in paper.PAPER_RANGES] == [
        ("steer", None, None),
        ("rear_pitch", -0.22, 0.27),
        ("front_pitch", -0.45, 0.50),
    ]


RESULT_TYPES = {
    "CylinderLengths": ("steer_right", "steer_left", "rear_pitch", "front_pitch"),
    "ActuatedAngles": ("theta_r", "phi", "theta_f"),
    "IKJoints": ("theta_r", "phi", "psi", "theta_f"),
    "IKSolution": ("joints", "lengths", "stroke_margin", "residual", "reachable"),
    "TurningRadius": ("rear", "front"),
    "MinTurningRadius": ("phi_left", "left", "phi_right", "right"),
    "VehiclePath": ("t", "phi", "rear", "front", "offtracking"),
    "NoseRise": ("front_pitch", "theta_f", "nose", "dz_dl"),
    "OilVolume": ("cap", "rod"),
    "OilVolumes": ("steer_right", "steer_left", "rear_pitch", "rear_pitch_total", "front_pitch", "total"),
}


@pytest.mark.parametrize("name", RESULT_TYPES)
def test_result_types_are_documented_named_tuples_of_core(name):
    cls = getattr(_core, name)
    assert issubclass(cls, tuple) and cls._fields == RESULT_TYPES[name]
    assert cls.__module__ == "asmkin._core" and cls.__qualname__ == name
    assert cls.__doc__ and all(getattr(cls, f).__doc__ for f in cls._fields)
    assert list(cls.__annotations__) == list(cls._fields)  # the types a stub can write as a typing.NamedTuple
    for module in (asmkin, asmkin.kinematics, asmkin.modes):
        if hasattr(module, name):
            assert getattr(module, name) is cls


def test_results_unpack_compare_and_pickle():
    m = asmkin.Mechanism.reference()
    lengths = m.cylinder_lengths([0.0, 0.1], 0.1, -0.1)
    right, left, rear, front = lengths
    for value, field in zip((right, left, rear, front), lengths._fields):
        np.testing.assert_array_equal(value, getattr(lengths, field))
    assert list(lengths._asdict()) == list(RESULT_TYPES["CylinderLengths"])
    sol = m.orientation_ik(pitch=0.3)
    again = pickle.loads(pickle.dumps(sol))
    assert type(again) is asmkin.IKSolution and type(again.lengths) is asmkin.CylinderLengths
    assert again == sol
    r = m.min_turning_radius()
    assert pickle.loads(pickle.dumps(r)) == r and r.left == m.turning_radius(r.phi_left)


def test_nested_result_fields_name_their_types():
    assert asmkin.IKSolution.__annotations__["lengths"] == "CylinderLengths"
    assert asmkin.MinTurningRadius.__annotations__["left"] == "TurningRadius"
    assert asmkin.OilVolumes.__annotations__["total"] == "OilVolume"
    assert asmkin.ActuatedAngles.__annotations__["phi"] == "numpy.ndarray | None"


def test_oil_volume_net_is_cap_plus_rod():
    v = asmkin.OilVolume(np.float64(2.5e-4), np.float64(-1.5e-4))
    assert v.net == pytest.approx(1.0e-4, rel=1e-15)
    assert "cap + rod" in type(v).net.__doc__


def test_workspace_constructor_and_repr():
    pts = np.zeros((6, 3))
    w = asmkin.Workspace(pts, None, None, [1, 2, 3, 1], {"theta_r": np.zeros(1)})
    assert w.shape == (1, 2, 3, 1) and len(w) == 6 and w.points is pts and w.joints is None
    assert repr(w) == "Workspace(6 points, shape=(1, 2, 3, 1))"
    with pytest.raises(IndexError):
        asmkin.Workspace(pts, None, None, (1, 2), {})
