"""Reader of the membranes' VTK snapshots, RUN_DIR/cells_NNNNNN.vtp (docs/run-directory.md, "VTK
snapshots"): VTK XML PolyData, one piece per cell, appended binary with UInt64 headers, zlib
blocks (vtkZLibDataCompressor) or uncompressed. Python's xml module reads the XML part, numpy
and zlib the appended arrays. Used by scripts/plot_run.py.

    read_vtp(path) -> dict: points (N, 3) [a0], velocity (N, 3) [U_wall], cell_id (N,),
                            triangles (M, 3) indices into points, J_s, T_iso, T1 (M,)
"""
import struct
import xml.etree.ElementTree as ET
import zlib

import numpy as np

_TYPES = {"Float32": "<f4", "Float64": "<f8", "Int32": "<i4", "Int64": "<i8", "UInt8": "<u1"}


def _decode(data, at, compressed):
    """The bytes of the appended array whose header starts at data[at]."""
    if not compressed:
        (n,) = struct.unpack_from("<Q", data, at)
        return data[at + 8:at + 8 + n]
    blocks, size, last = struct.unpack_from("<3Q", data, at)
    csizes = struct.unpack_from("<%dQ" % blocks, data, at + 24)
    pos = at + 24 + 8 * blocks
    out = []
    for b, c in enumerate(csizes):
        out.append(zlib.decompress(data[pos:pos + c]))
        pos += c
        want = last if (b == blocks - 1 and last) else size
        if len(out[-1]) != want:
            raise ValueError("zlib block %d: %d bytes, header says %d" % (b, len(out[-1]), want))
    return b"".join(out)


def read_vtp(path):
    with open(path, "rb") as f:
        data = f.read()
    mark = data.find(b'<AppendedData encoding="raw">')
    if mark < 0:
        raise ValueError(path + ": no raw appended data")
    base = data.index(b"_", mark) + 1
    root = ET.fromstring(data[:mark].decode() + "</VTKFile>")
    if root.get("type") != "PolyData" or root.get("byte_order") != "LittleEndian" \
            or root.get("header_type") != "UInt64":
        raise ValueError(path + ": not a little-endian UInt64-header PolyData file")
    compressed = root.get("compressor") == "vtkZLibDataCompressor"
    parts = {k: [] for k in ("points", "velocity", "cell_id", "triangles", "J_s", "T_iso", "T1")}
    first = 0  # the piece's first point among all pieces' points
    for piece in root.iter("Piece"):
        n = int(piece.get("NumberOfPoints"))
        arrays = {}
        for a in piece.iter("DataArray"):
            raw = _decode(data, base + int(a.get("offset")), compressed)
            v = np.frombuffer(raw, dtype=_TYPES[a.get("type")])
            comps = int(a.get("NumberOfComponents", "1"))
            arrays[a.get("Name")] = v.reshape(-1, comps) if comps > 1 else v
        off = arrays["offsets"].astype(np.int64)
        if np.any(np.diff(np.concatenate(([0], off))) != 3):
            raise ValueError(path + ": polygons other than triangles")
        parts["triangles"].append(arrays["connectivity"].astype(np.int64).reshape(-1, 3) + first)
        for k in ("velocity", "cell_id", "J_s", "T_iso", "T1"):
            parts[k].append(arrays[k])
        parts["points"].append(arrays["Points"])
        first += n
    return {k: np.concatenate(v) for k, v in parts.items()}
