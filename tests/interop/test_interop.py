"""Every file hyperslice writes, read back by the tools its users have (VTK 9.1's readers,
meshio, ParaView 5.11's pvpython), and the README's table of what survives made from their
answers (tests/interop/read_back.py asks each tool).

usage: test_interop.py HYPERSLICE WORKDIR [--write-readme]
Checks what each tool must keep (EXPECT below), then that the README's table is the one these
answers make; --write-readme rewrites it. ParaView is the unpacked .deb that scripts/setup.sh puts
in tests/interop/paraview (or $HS_PVPYTHON); without it its column is not checked (said so).
HS_TEST_SEED sets the meshes' seed (default 1)."""
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from checks import check, run, status  # noqa: E402
ROOT = os.path.dirname(os.path.dirname(HERE))
README = os.path.join(ROOT, "README.md")
BEGIN = "<!-- interop table: made by tests/interop/test_interop.py --write-readme; checked by ctest -->"
END = "<!-- end of the interop table -->"

# The files, what each is, and what a tool must find in it (point data, field data), by tool.
FILES = [
    ("section.vtp", "`.vtp` section (zlib, the default)"),
    ("section_raw.vtp", "`.vtp` section, `--no-compress`"),
    ("crossings.vtp", "`.vtp` with `--crossings`"),
    ("sweep.pvd", "`.pvd` sweep (3 offsets)"),
    ("section.pvtp", "`.pvtp` (one piece)"),
    ("section.ply", "`.ply` section"),
    ("crossings_crossings.ply", "`_crossings.ply` (the curves alone)"),
    ("section.obj", "`.obj` section"),
    ("crossings.obj", "`.obj` with `--crossings`"),
    ("sweep.glb", "`.glb` sweep, `--no-compress`"),
    ("complex.vtu", "`.vtu` complex (zlib, the default)"),
    ("complex_raw.vtu", "`.vtu` complex, `--no-compress`"),
]
SECTION = {"point_data": ["Normals", "angle", "rgb"], "field_data": ["normal", "unit_normal", "e1", "offset", "euler"]}
COMPLEX = {"point_data": ["w", "R4", "normal4", "param"], "cell_data": ["tet"], "field_data": ["projection"]}
EXPECT = {
    "vtk": {"section.vtp": SECTION, "section_raw.vtp": SECTION, "section.pvtp": {"point_data": ["Normals", "angle", "rgb"]},
            "crossings.vtp": {"point_data": ["self_intersection"], "field_data": ["self_intersection_curves"]},
            "section.ply": {"point_data": ["Normals", "RGB", "TCoords"]}, "section.obj": {"point_data": ["Normals", "TCoords"]},
            "sweep.glb": {"point_data": ["COLOR_0", "NORMAL", "TEXCOORD_0"]}, "complex.vtu": COMPLEX, "complex_raw.vtu": COMPLEX},
    "meshio": {"section.ply": {"point_data": ["angle", "s", "t", "u", "v", "red", "nx"]},
               "section.obj": {"point_data": ["obj:vn", "obj:vt"]}, "crossings.obj": {"point_data": ["obj:vn", "obj:vt"]},
               "complex.vtu": COMPLEX, "complex_raw.vtu": COMPLEX},
    "paraview": {"section.vtp": SECTION, "section_raw.vtp": SECTION, "sweep.pvd": SECTION, "section.pvtp": {"point_data": ["rgb"]},
                 "crossings.vtp": {"point_data": ["self_intersection"]}, "section.ply": {"point_data": ["RGB", "TCoords"]},
                 "sweep.glb": {"point_data": ["COLOR_0"]}, "complex.vtu": COMPLEX, "complex_raw.vtu": COMPLEX},
}
TOOLS = [("vtk", "VTK 9.1 (its readers)"), ("meshio", "meshio 5.3"), ("paraview", "ParaView 5.11 (pvpython)")]


def make_files(hs, d, seed):
    t, k = os.path.join(d, "t.hsc"), os.path.join(d, "k.hsc")
    run(hs, "mesh", "--sites", "2000", "--seed", seed, "-q", "-o", t, "--vtu", os.path.join(d, "complex.vtu"))
    run(hs, "mesh", "--sites", "2000", "--seed", seed, "-q", "-o", os.path.join(d, "t2.hsc"), "--vtu",
        os.path.join(d, "complex_raw.vtu"), "--no-compress")
    run(hs, "mesh", "--model", "klein3", "--sites", "2000", "--seed", seed, "-q", "-o", k)
    section = json.loads(run(hs, "slice", t, "--offset", "2.9", "-o", os.path.join(d, "section.vtp"), "--json"))
    run(hs, "slice", t, "--offset", "2.9", "-o", os.path.join(d, "section_raw.vtp"), "--no-compress")
    for ext in ("ply", "obj", "pvtp"):
        run(hs, "slice", t, "--offset", "2.9", "-o", os.path.join(d, "section." + ext))
    run(hs, "slice", t, "--sweep", "1:3:3", "-o", os.path.join(d, "sweep.vtp"))
    run(hs, "slice", t, "--sweep", "1:3:3", "-o", os.path.join(d, "sweep.glb"), "--no-compress")
    for ext in ("vtp", "ply", "obj"):
        run(hs, "slice", k, "--offset", "0.5", "--crossings", "-o", os.path.join(d, "crossings." + ext))
    return section


def ask(command, d):
    r = subprocess.run(command + [d], capture_output=True, text=True, timeout=600)
    for line in r.stdout.splitlines():
        if line.startswith("HS-READ-BACK "):
            return json.loads(line[len("HS-READ-BACK "):])
    raise RuntimeError("%s gave no answer: %s" % (" ".join(command), (r.stderr or r.stdout)[-500:]))


def cell(answer):
    if "error" in answer:
        why = answer["error"]
        if "Could not deduce file format" in why or "no reader" in why or "no VTK reader" in why or "no .pvd" in why:
            return "no reader"
        if "element edge" in why or why.startswith("SystemExit"):
            return "refused (no PLY `edge` element)"
        return "refused"
    parts = []
    arrays = answer.get("point_data", []) + ["cells: " + x for x in answer.get("cell_data", []) if x != "GroupIds"]
    parts.append(", ".join(arrays) if arrays else "geometry only")
    fd = answer.get("field_data", [])
    if "normal" in fd:
        parts.append("the hyperplane in field data")
    elif "projection" in fd:
        parts.append("field data `projection`")
    if answer.get("times"):
        parts.append("%d time steps" % answer["times"])
    if answer.get("cells") == 0 and answer.get("points", 0) > 0:
        parts.append("points only (no lines)")
    return "; ".join(parts)


def table(answers):
    cols = [(t, name) for t, name in TOOLS if t in answers]
    lines = ["| file | " + " | ".join(name for _, name in cols) + " |", "| --- |" + " --- |" * len(cols)]
    for f, what in FILES:
        lines.append("| " + what + " | " + " | ".join(cell(answers[t][f]) for t, _ in cols) + " |")
    return "\n".join(lines)


def main(hs, work, write):
    os.makedirs(work, exist_ok=True)
    seed = os.environ.get("HS_TEST_SEED", "1")
    section = make_files(hs, work, seed)
    answers = {"vtk": ask(["/usr/bin/python3", os.path.join(HERE, "read_back.py"), "vtk"], work),
               "meshio": ask(["/usr/bin/python3", os.path.join(HERE, "read_back.py"), "meshio"], work)}
    pv = os.environ.get("HS_PVPYTHON") or os.path.join(HERE, "paraview", "usr", "bin", "pvpython")
    if os.access(pv, os.X_OK):
        answers["paraview"] = ask([pv, os.path.join(HERE, "read_back.py"), "paraview"], work)
    else:
        print("      ParaView: not run (no pvpython at %s; scripts/setup.sh unpacks Debian's paraview there)" % pv)
    for tool, files in EXPECT.items():
        if tool not in answers:
            continue
        for f, want in files.items():
            got = answers[tool][f]
            missing = [(k, x) for k, xs in want.items() for x in xs if x not in got.get(k, [])]
            check("error" not in got and not missing, "%s reads %s with %s%s" % (
                tool, f, ", ".join(x for xs in want.values() for x in xs),
                "" if not missing and "error" not in got else ": missing %s %s" % (missing, got.get("error", ""))))
    for tool in ("vtk", "paraview"):
        if tool in answers:
            got = answers[tool]["section.vtp"]
            check(got.get("points") == section["vertices"] and got.get("cells") == section["triangles"],
                  "%s: the .vtp's %s points and %s cells are the section's %d vertices and %d triangles" % (
                      tool, got.get("points"), got.get("cells"), section["vertices"], section["triangles"]))
    made = table(answers)
    text = open(README).read()
    if BEGIN not in text or END not in text:
        check(False, "the README has the interop table's markers")
        return 1
    head, rest = text.split(BEGIN, 1)
    body, tail = rest.split(END, 1)
    if write:
        open(README, "w").write(head + BEGIN + "\n" + made + "\n" + END + tail)
        print("      wrote the table into README.md")
    else:
        # Without pvpython, only the columns of the tools that ran are compared.
        def rows(markdown, keep):
            out = []
            for line in markdown.strip().splitlines():
                cells = [c.strip() for c in line.strip().strip("|").split("|")]
                out.append([cells[0]] + [cells[1 + j] for j in keep if 1 + j < len(cells)])
            return out
        ran = [j for j, (t, _) in enumerate(TOOLS) if t in answers]
        want = rows(made, range(len(ran)))
        have = rows(body, ran)
        check(have == want, "the README's table is the one the tools' answers make" +
              ("" if have == want else " (rewrite it: tests/interop/test_interop.py %s %s --write-readme):\n%s" % (
                  hs, work, made)))
    return status()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2], "--write-readme" in sys.argv[3:]))
