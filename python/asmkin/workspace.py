"""The materialised workspace (section 5, Fig. 11) and its export to CSV, NPZ and PLY."""

from pathlib import Path
from typing import Any, Optional, Union

import numpy as np

PathLike = Union[str, Path]

#: Names of the joint columns, in order.
JOINT_NAMES = ("theta_r", "phi", "psi", "theta_f")


class Workspace:
    """Front-unit centres O5 in the rear frame over a joint grid, from ``Mechanism.workspace``.

    Attributes:
        points: (N, 3) float64 [m], O5 in the rear frame 1.
        joints: (N, 4) float64 [rad], columns theta_r, phi, psi, theta_f; None if not requested.
        poses: (N, 4, 4) float64, the poses ¹T₅; None if not requested.
        shape: (n_rear, n_steer, n_roll, n_front): ``points.reshape(*shape, 3)`` is the grid.
        axes: the sample values of each joint [rad], keys theta_r, phi, psi, theta_f.
    """

    __slots__ = ("axes", "joints", "points", "poses", "shape")

    def __init__(
        self,
        points: np.ndarray,
        joints: Optional[np.ndarray],
        poses: Optional[np.ndarray],
        shape: tuple[int, int, int, int],
        axes: dict[str, np.ndarray],
    ):
        self.points, self.joints, self.poses, self.axes = points, joints, poses, axes
        self.shape: tuple[int, int, int, int] = (shape[0], shape[1], shape[2], shape[3])

    def __len__(self) -> int:
        return len(self.points)

    def __repr__(self) -> str:
        return f"Workspace({len(self)} points, shape={self.shape})"

    def to_csv(self, path: PathLike) -> Path:
        """Writes x, y, z [m] and, if present, the joints [rad], one row per point, with a header."""
        path = Path(path)
        columns, header = [self.points], ["x", "y", "z"]
        if self.joints is not None:
            columns.append(self.joints)
            header += list(JOINT_NAMES)
        np.savetxt(path, np.hstack(columns), delimiter=",", header=",".join(header), comments="", fmt="%.17g")
        return path

    def to_npz(self, path: PathLike) -> Path:
        """Writes points, joints and poses (where present), shape and the axes to a compressed .npz."""
        path = Path(path)
        arrays: dict[str, Any] = {"points": self.points, "shape": np.asarray(self.shape)}
        arrays.update({f"axis_{k}": v for k, v in self.axes.items()})
        if self.joints is not None:
            arrays["joints"] = self.joints
        if self.poses is not None:
            arrays["poses"] = self.poses
        np.savez_compressed(path, **arrays)
        return path

    def to_ply(self, path: PathLike) -> Path:
        """Writes a binary little-endian PLY point cloud (ParaView, MeshLab): float x, y, z [m] and, if
        present, the joints [rad] as float vertex properties. float32 keeps it readable everywhere; it
        rounds positions to about 0.1 µm at these sizes."""
        path = Path(path)
        fields = [("x", "<f4"), ("y", "<f4"), ("z", "<f4")]
        if self.joints is not None:
            fields += [(name, "<f4") for name in JOINT_NAMES]
        vertices = np.empty(len(self), dtype=fields)
        for i, axis in enumerate("xyz"):
            vertices[axis] = self.points[:, i]
        if self.joints is not None:
            for i, name in enumerate(JOINT_NAMES):
                vertices[name] = self.joints[:, i]
        header = [
            "ply",
            "format binary_little_endian 1.0",
            "comment asmkin workspace: O5 in the rear frame [m]",
            f"element vertex {len(self)}",
        ]
        header += [f"property float {name}" for name, _ in fields]
        header.append("end_header")
        with path.open("wb") as f:
            f.write(("\n".join(header) + "\n").encode("ascii"))
            f.write(vertices.tobytes())
        return path
