#!/usr/bin/env python3
"""Writes an OBJ scene (with its MTL) as glTF and PLY, for the test that every
format of the same scene renders the same image (tests/scene_formats_test.cpp).

  scripts/write_scene_formats.py SCENE.obj OUT_DIR

writes into OUT_DIR, named after the OBJ:
  NAME.gltf + NAME.bin   glTF 2.0 with an external buffer, materials as
                         tracelab reads them (docs/design/scene-formats.md)
  NAME.glb               the same, one binary file
  NAME-ascii.ply, NAME-le.ply, NAME-be.ply
                         the geometry and normals (PLY has no materials), in
                         ASCII, binary little- and big-endian

Bit for bit: every number is the float32 tracelab's OBJ loader reads
(tinyobjloader's parser, emulated below), written as those very bits (binary)
or as a decimal Assimp's PLY parser reads back to them (ASCII, checked by
emulating that parser). Faces keep their order; vertices are unwelded per
(position, normal) pair, as PLY and glTF store one normal per vertex. PLY
keeps polygons (tracelab splits them as OBJ faces); glTF stores triangles,
so quads are split here by tracelab's own rule (polygon_triangulation.h)
and larger faces as a fan (convex faces only: the bundled and shared
scenes have none). Python 3 standard library only.
"""
import ctypes
import ctypes.util
import json
import math
import os
import struct
import sys

F32 = struct.Struct("<f")


def f32(x):
    """x rounded to float32, as a Python float (double)."""
    return F32.unpack(F32.pack(x))[0]


def tinyobj_real(text):
    """tinyobjloader 2.0.0rc10's tryParseDouble, then the cast to float."""
    s, i, n = text, 0, len(text)
    mantissa, exponent, sign = 0.0, 0, 1.0
    if i < n and s[i] in "+-":
        sign = -1.0 if s[i] == "-" else 1.0
        i += 1
    leading_dot = i < n and s[i] == "."
    if not leading_dot:
        read = 0
        while i < n and s[i].isdigit():
            mantissa = mantissa * 10 + int(s[i])
            i += 1
            read += 1
        if read == 0:
            return 0.0
    if i < n and s[i] == ".":
        i += 1
        read = 1
        lut = [1.0, 0.1, 0.01, 0.001, 0.0001, 0.00001, 0.000001, 0.0000001]
        while i < n and s[i].isdigit():
            mantissa += int(s[i]) * (lut[read] if read < len(lut) else math.pow(10.0, -read))
            read += 1
            i += 1
    if i < n and s[i] in "eE":
        i += 1
        exp_sign = 1
        if i < n and s[i] in "+-":
            exp_sign = -1 if s[i] == "-" else 1
            i += 1
        digits = 0
        while i < n and s[i].isdigit():
            exponent = exponent * 10 + int(s[i])
            i += 1
            digits += 1
        if digits == 0:
            return 0.0
        exponent *= exp_sign
    value = sign * (math.ldexp(mantissa * math.pow(5.0, exponent), exponent) if exponent else mantissa)
    return f32(value)


def powf(x, y):
    """C's powf, which Assimp's parser calls for an exponent."""
    global _libm
    if _libm is None:
        _libm = ctypes.CDLL(ctypes.util.find_library("m"))
        _libm.powf.restype = ctypes.c_float
        _libm.powf.argtypes = [ctypes.c_float, ctypes.c_float]
    return _libm.powf(x, y)


_libm = None


def assimp_real(text):
    """Assimp 5.2's fast_atoreal_move<float> for [-]digits[.digits][e[-]digits]."""
    negative = text.startswith("-")
    body = text[1:] if negative else text
    body, _, exponent = body.partition("e")
    whole, _, fraction = body.partition(".")
    f = f32(float(int(whole)))
    if fraction:
        digits = fraction[:15]
        pl = float(int(digits)) * [0.0, 0.1, 0.01, 0.001, 0.0001, 0.00001, 0.000001, 0.0000001,
                                   0.00000001, 0.000000001, 0.0000000001, 0.00000000001,
                                   0.000000000001, 0.0000000000001, 0.00000000000001,
                                   0.000000000000001][len(digits)]
        f = f32(f + f32(pl))
    if exponent:
        f = f32(f * powf(10.0, float(int(exponent))))
    return -f if negative else f


def ply_decimal(value):
    """A decimal text Assimp's PLY parser reads back as exactly `value`."""
    candidates = ["%.*f" % (places, value) for places in range(1, 16)]
    candidates += ["%.*e" % (places, value) for places in range(1, 15)]
    for text in candidates:
        back = assimp_real(text)
        if back == value and math.copysign(1.0, back) == math.copysign(1.0, value):
            return text
    # Tiny numbers: Assimp rounds the mantissa and the power of ten apart, so
    # search the mantissas next to the nearest.
    if value != 0.0:
        sign = "-" if value < 0 else ""
        exponent = math.floor(math.log10(abs(value)))
        for places in range(5, 10):
            nearest = round(abs(value) / 10.0 ** exponent * 10 ** places)
            for step in range(0, 400):
                for m in (nearest + step, nearest - step):
                    text = "%s%d.%0*de%d" % (sign, m // 10 ** places, places, m % 10 ** places,
                                             exponent)
                    if assimp_real(text) == value:
                        return text
    raise SystemExit("write_scene_formats: no decimal reads back as %r in Assimp's parser" % value)


def obj_lines(path):
    """The OBJ or MTL text as obj_loader.cpp normalises it: no BOM, one '\\n'
    per line ending, a word starting with '#' ends the line."""
    with open(path, "rb") as f:
        data = f.read().decode("latin-1")
    if data.startswith("\xef\xbb\xbf"):
        data = data[3:]
    data = data.replace("\r\n", "\n").replace("\r", "\n")
    for line in data.split("\n"):
        words = []
        for word in line.split():
            if word.startswith("#"):
                break
            words.append(word)
        yield words


def read_mtl(path):
    """name -> tracelab Material fields, as obj_loader's convert_material."""
    materials, current = {}, None
    if not os.path.isfile(path):
        return materials
    for words in obj_lines(path):
        if not words:
            continue
        key = words[0]
        if key == "newmtl":
            current = {"Kd": [0.0] * 3, "Ks": [0.0] * 3, "Ke": [0.0] * 3, "Ni": 1.0, "illum": 0}
            materials[words[1] if len(words) > 1 else ""] = current
        elif current is not None and key in ("Kd", "Ks", "Ke"):
            current[key] = [tinyobj_real(w) for w in (words[1:4] + [words[1]] * 3)[:3]]
        elif current is not None and key == "Ni":
            current["Ni"] = tinyobj_real(words[1])
        elif current is not None and key == "illum":
            current["illum"] = int(words[1])
    out = {}
    for name, m in materials.items():
        clamp = lambda c, hi: [min(max(v, 0.0), hi) for v in c]
        kind = {3: "mirror", 5: "mirror", 4: "dielectric", 6: "dielectric", 7: "dielectric"}
        out[name] = {
            "kind": kind.get(m["illum"], "diffuse"),
            "diffuse": clamp(m["Kd"], 1.0),
            "specular": clamp(m["Ks"], 1.0),
            "emission": clamp(m["Ke"], 1e6),
            "ior": m["Ni"] if 0.001 <= m["Ni"] <= 10.0 else 1.5,
        }
    return out


def read_obj(path):
    positions, normals, faces = [], [], []  # face: (material name or None, [(v, vn or -1)])
    materials, material = {}, None
    folder = os.path.dirname(path)
    for words in obj_lines(path):
        if not words:
            continue
        key = words[0]
        if key == "v":
            positions.append(tuple(tinyobj_real(w) for w in words[1:4]))
        elif key == "vn":
            normals.append(tuple(tinyobj_real(w) for w in words[1:4]))
        elif key == "mtllib":
            for name in words[1:]:
                materials.update(read_mtl(os.path.join(folder, name)))
        elif key == "usemtl":
            material = words[1] if len(words) > 1 else None
        elif key == "f":
            corners = []
            for corner in words[1:]:
                parts = corner.split("/")
                v = int(parts[0])
                v = v - 1 if v > 0 else len(positions) + v
                vn = -1
                if len(parts) > 2 and parts[2]:
                    vn = int(parts[2])
                    vn = vn - 1 if vn > 0 else len(normals) + vn
                corners.append((v, vn))
            faces.append((material if material in materials else None, corners))
    return positions, normals, faces, materials


def split_face(corners, positions):
    """Triangles of corner positions within the face, as tracelab splits them."""
    n = len(corners)
    if n == 3:
        return [(0, 1, 2)]
    if n == 4:
        p = [positions[v] for v, _ in corners]

        def length2(a, b):  # float arithmetic, left to right, as polygon_triangulation.cpp
            e = [f32(b[i] - a[i]) for i in range(3)]
            return f32(f32(f32(e[0] * e[0]) + f32(e[1] * e[1])) + f32(e[2] * e[2]))

        if length2(p[0], p[2]) < length2(p[1], p[3]):
            return [(0, 1, 2), (0, 2, 3)]
        return [(0, 1, 3), (1, 2, 3)]
    return [(0, i, i + 1) for i in range(1, n - 1)]


class Vertices:
    """Unwelded vertices: one per (position, normal) pair, in first use order."""

    def __init__(self, positions, normals):
        self.positions, self.normals = positions, normals
        self.index, self.pairs = {}, []

    def of(self, v, vn):
        key = (v, vn)
        if key not in self.index:
            self.index[key] = len(self.pairs)
            self.pairs.append(key)
        return self.index[key]

    def position(self, i):
        return self.positions[self.pairs[i][0]]

    def normal(self, i):
        vn = self.pairs[i][1]
        return self.normals[vn] if vn >= 0 else (0.0, 0.0, 0.0)


def gltf_material(name, m):
    base = m["diffuse"] + [1.0]
    out = {"name": name, "pbrMetallicRoughness": {"baseColorFactor": base, "metallicFactor": 0.0,
                                                  "roughnessFactor": 1.0}}
    extensions = {}
    emission = m["emission"]
    strength = max(emission)
    if strength > 1.0:
        out["emissiveFactor"] = [e / strength for e in emission]
        extensions["KHR_materials_emissive_strength"] = {"emissiveStrength": strength}
    elif strength > 0.0:
        out["emissiveFactor"] = emission
    if m["kind"] == "mirror":
        out["pbrMetallicRoughness"].update(metallicFactor=1.0, roughnessFactor=0.0)
        extensions["KHR_materials_specular"] = {"specularColorFactor": m["specular"],
                                                "specularFactor": 1.0}
    elif m["kind"] == "dielectric":
        extensions["KHR_materials_transmission"] = {"transmissionFactor": 1.0}
        extensions["KHR_materials_ior"] = {"ior": m["ior"]}
    if extensions:
        out["extensions"] = extensions
    return out


def write_gltf(name, out_dir, positions, normals, faces, materials):
    vertices = Vertices(positions, normals)
    # Primitives: runs of triangles with one material and the same normals
    # (all three corners with vn, or flat), in face order.
    runs = []
    for material, corners in faces:
        for t in split_face(corners, positions):
            tri = [corners[c] for c in t]
            smooth = all(vn >= 0 for _, vn in tri)
            ids = [vertices.of(v, vn if smooth else -1) for v, vn in tri]
            key = (material, smooth)
            if not runs or runs[-1][0] != key:
                runs.append((key, []))
            runs[-1][1].extend(ids)
    count = len(vertices.pairs)
    blob = bytearray()
    for i in range(count):
        blob += struct.pack("<3f", *vertices.position(i))
    lo = [min(vertices.position(i)[c] for i in range(count)) for c in range(3)]
    hi = [max(vertices.position(i)[c] for i in range(count)) for c in range(3)]
    views = [{"buffer": 0, "byteOffset": 0, "byteLength": len(blob)}]
    accessors = [{"bufferView": 0, "componentType": 5126, "count": count, "type": "VEC3",
                  "min": lo, "max": hi}]
    normal_accessor = None
    if normals:
        start = len(blob)
        for i in range(count):
            blob += struct.pack("<3f", *vertices.normal(i))
        views.append({"buffer": 0, "byteOffset": start, "byteLength": len(blob) - start})
        normal_accessor = len(accessors)
        accessors.append({"bufferView": 1, "componentType": 5126, "count": count, "type": "VEC3"})
    names = sorted({m for (m, _), _ in runs if m is not None})
    material_index = {m: i for i, m in enumerate(names)}
    primitives = []
    for (material, smooth), ids in runs:
        start = len(blob)
        blob += struct.pack("<%dI" % len(ids), *ids)
        views.append({"buffer": 0, "byteOffset": start, "byteLength": len(blob) - start})
        accessors.append({"bufferView": len(views) - 1, "componentType": 5125, "count": len(ids),
                          "type": "SCALAR"})
        primitive = {"attributes": {"POSITION": 0}, "indices": len(accessors) - 1, "mode": 4}
        if smooth and normal_accessor is not None:
            primitive["attributes"]["NORMAL"] = normal_accessor
        if material is not None:
            primitive["material"] = material_index[material]
        primitives.append(primitive)
    used = sorted({e for m in names for e in gltf_material(m, materials[m]).get("extensions", {})})
    document = {
        "asset": {"version": "2.0", "generator": "tracelab scripts/write_scene_formats.py"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0, "name": name}],
        "meshes": [{"name": name, "primitives": primitives}],
        "materials": [gltf_material(m, materials[m]) for m in names],
        "accessors": accessors, "bufferViews": views,
    }
    if used:
        document["extensionsUsed"] = used
    if not names:
        del document["materials"]
    with open(os.path.join(out_dir, name + ".bin"), "wb") as f:
        f.write(blob)
    document["buffers"] = [{"byteLength": len(blob), "uri": name + ".bin"}]
    with open(os.path.join(out_dir, name + ".gltf"), "w") as f:
        json.dump(document, f)
    document["buffers"] = [{"byteLength": len(blob)}]
    text = json.dumps(document).encode()
    text += b" " * (-len(text) % 4)
    blob += b"\0" * (-len(blob) % 4)
    glb = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(text) + 8 + len(blob))
    glb += struct.pack("<II", len(text), 0x4E4F534A) + text
    glb += struct.pack("<II", len(blob), 0x004E4942) + bytes(blob)
    with open(os.path.join(out_dir, name + ".glb"), "wb") as f:
        f.write(glb)


def write_ply(name, out_dir, positions, normals, faces):
    vertices = Vertices(positions, normals)
    polygons = [[vertices.of(v, vn) for v, vn in corners] for _, corners in faces]
    count = len(vertices.pairs)
    properties = ["x", "y", "z"] + (["nx", "ny", "nz"] if normals else [])
    rows = [vertices.position(i) + (vertices.normal(i) if normals else ()) for i in range(count)]
    for format_name, suffix, endian in (("ascii", "ascii", None),
                                        ("binary_little_endian", "le", "<"),
                                        ("binary_big_endian", "be", ">")):
        header = ["ply", "format %s 1.0" % format_name,
                  "comment written by tracelab scripts/write_scene_formats.py",
                  "element vertex %d" % count]
        header += ["property float %s" % p for p in properties]
        header += ["element face %d" % len(polygons), "property list uchar int vertex_indices",
                   "end_header"]
        with open(os.path.join(out_dir, "%s-%s.ply" % (name, suffix)), "wb") as f:
            f.write(("\n".join(header) + "\n").encode())
            if endian is None:
                lines = [" ".join(ply_decimal(x) for x in row) for row in rows]
                lines += ["%d %s" % (len(p), " ".join(map(str, p))) for p in polygons]
                f.write(("\n".join(lines) + "\n").encode())
            else:
                row_format = struct.Struct(endian + "%df" % len(properties))
                f.write(b"".join(row_format.pack(*row) for row in rows))
                f.write(b"".join(struct.pack(endian + "B%di" % len(p), len(p), *p)
                                 for p in polygons))


def main():
    if len(sys.argv) != 3:
        raise SystemExit("usage: write_scene_formats.py SCENE.obj OUT_DIR")
    obj, out_dir = sys.argv[1], sys.argv[2]
    os.makedirs(out_dir, exist_ok=True)
    name = os.path.splitext(os.path.basename(obj))[0]
    positions, normals, faces, materials = read_obj(obj)
    write_gltf(name, out_dir, positions, normals, faces, materials)
    write_ply(name, out_dir, positions, normals, faces)


if __name__ == "__main__":
    main()
