#!/usr/bin/env python3
"""CalculiX (ccx 2.20) input deck of the forming demo's default scene (docs/fe-demo-calculix.md).

The scene of fe_demo/scenes/strip_bending.prm on the same gmsh mesh (meshes/strip_bending.msh):
plane-strain half model, strip 0.7 x 50 mm (Alclad 2024, J2 with the demo's Voce hardening as a
*PLASTIC table), pad 60 x 50 mm neo-Hookean in a rigid container (symmetry x = 0, wall, floor),
a rigid punch (nose radius 19 mm plus a vertical flank) driven 28 mm down, penalty contact, then
the release for springback (friction off, the tools moved away from the pinned strip).

The deck is written in millimetres, newtons and MPa: CalculiX has no units, but some of its
contact defaults are absolute lengths sized for millimetre models. The mid-line node list
(midline.csv, reference coordinates in metres) goes beside it for ccx_midline.py.

    python3 fe_demo/crosscheck/calculix_deck.py --output DIR [--pad-friction 0.3] [options]
"""
import argparse
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_MESH = os.path.join(HERE, "..", "..", "meshes", "strip_bending.msh")

# The default scene's values (fe_demo/scenes/strip_bending.prm), SI units.
SCENE = {
    "strip_E": 72e9, "strip_nu": 0.33, "yield": 270e6, "voce_Q": 235.3e6, "voce_b": 13.34,
    "pad_G": 4.52e6, "pad_nu": 0.49,
    "thickness": 0.7e-3, "punch_radius": 19e-3, "stroke": 28e-3, "steps": 112,
    "penalty": 5e12, "delta_min": 2.5e-6, "punch_friction": 0.1,
}
MM = 1e3  # metres -> millimetres
MPA = 1e-6  # Pa -> MPa


def fail(message):
    sys.stderr.write("calculix_deck: " + message + "\n")
    sys.exit(2)


def read_msh22(path):
    """Nodes {id: (x, y)} and quads [(physical id, [n1..n4])] of a gmsh MSH 2.2 ASCII file."""
    with open(path) as f:
        lines = [line.strip() for line in f]
    if "$Nodes" not in lines or "$Elements" not in lines:
        fail("mesh '%s' is not a gmsh MSH 2.2 ASCII file" % path)
    i = lines.index("$Nodes")
    nodes = {}
    for line in lines[i + 2:i + 2 + int(lines[i + 1])]:
        tag, x, y, _ = line.split()
        nodes[int(tag)] = (float(x), float(y))
    i = lines.index("$Elements")
    quads = []
    for line in lines[i + 2:i + 2 + int(lines[i + 1])]:
        v = [int(t) for t in line.split()]
        if v[1] == 3:  # 4-node quadrangle: id, type, ntags, physical, entity, nodes
            quads.append((v[3], v[3 + v[2]:3 + v[2] + 4]))
    return nodes, quads


class Model:
    """Nodes (mm) and 8-node elements of the deck, numbered from 1."""

    def __init__(self):
        self.xy = {}
        self.elements = {}  # set name -> [(element id, [8 node ids])]
        self._edges = {}
        self._next_element = 1

    def node(self, x, y):
        n = len(self.xy) + 1
        self.xy[n] = (x, y)
        return n

    def midside(self, a, b):
        key = (min(a, b), max(a, b))
        if key not in self._edges:  # straight edges: the midpoint, as FE_Q(2) on the gmsh mesh
            (xa, ya), (xb, yb) = self.xy[a], self.xy[b]
            self._edges[key] = self.node(0.5 * (xa + xb), 0.5 * (ya + yb))
        return self._edges[key]

    def quad8(self, elset, corners, mids=None):
        xs = [self.xy[c] for c in corners]
        area2 = sum(xs[k][0] * xs[(k + 1) % 4][1] - xs[(k + 1) % 4][0] * xs[k][1] for k in range(4))
        if area2 < 0:  # CalculiX wants the corners anticlockwise
            corners = [corners[0], corners[3], corners[2], corners[1]]
            mids = None if mids is None else [mids[3], mids[2], mids[1], mids[0]]
        if mids is None:
            mids = [self.midside(corners[k], corners[(k + 1) % 4]) for k in range(4)]
        e = self._next_element
        self._next_element += 1
        self.elements.setdefault(elset, []).append((e, list(corners) + list(mids)))
        return e


def build_bodies(model, mesh_path):
    nodes, quads = read_msh22(mesh_path)
    gmsh_to_deck = {}
    for physical, corners in quads:
        if physical not in (1, 2):
            fail("mesh quad with physical id %d: expected 1 (strip) or 2 (pad)" % physical)
        for c in corners:
            if c not in gmsh_to_deck:
                x, y = nodes[c]
                gmsh_to_deck[c] = model.node(x * MM, y * MM)
        model.quad8("STRIP" if physical == 1 else "PAD", [gmsh_to_deck[c] for c in corners])


def punch_outline(radius, tip_y, flank_height, n_arc, n_flank):
    """Points along the punch surface from the tip (x = 0) round the nose and up the flank, with
    the inward normal at each: the nose is x = R sin t, y = tip + R (1 - cos t)."""
    pts = []
    for k in range(2 * n_arc + 1):
        t = 0.5 * math.pi * k / (2 * n_arc)
        pts.append(((radius * math.sin(t), tip_y + radius * (1 - math.cos(t))), (-math.sin(t), math.cos(t))))
    for k in range(1, 2 * n_flank + 1):
        pts.append(((radius, tip_y + radius + flank_height * k / (2 * n_flank)), (-1.0, 0.0)))
    return pts


def build_punch(model, radius, tip_y, depth, flank_height, n_arc, n_flank):
    """One layer of quadratic elements whose outer face is the punch surface; every node of it is
    driven, so the layer moves as a rigid body and its stiffness does not enter."""
    outline = punch_outline(radius, tip_y, flank_height, n_arc, n_flank)
    outer = [model.node(*p) for p, _ in outline]
    inner = [model.node(p[0] + depth * nx, p[1] + depth * ny) for p, (nx, ny) in outline]
    radial = {k: model.node(p[0] + 0.5 * depth * nx, p[1] + 0.5 * depth * ny)
              for k, (p, (nx, ny)) in enumerate(outline) if k % 2 == 0}
    for k in range(0, len(outline) - 2, 2):
        # corners outer k, outer k+2, inner k+2, inner k; the outer midside node on the true surface
        model.quad8("PUNCH", [outer[k], outer[k + 2], inner[k + 2], inner[k]],
                    [outer[k + 1], radial[k + 2], inner[k + 1], radial[k]])


def faces_on(model, elset, predicate):
    """(element, face label) of the element edges whose three nodes all satisfy predicate(x, y).
    CalculiX labels the edges of a plane element S1 = 1-2, S2 = 2-3, S3 = 3-4, S4 = 4-1."""
    faces = []
    for e, n in model.elements[elset]:
        for k in range(4):
            edge = (n[k], n[(k + 1) % 4], n[4 + k])
            if all(predicate(*model.xy[m]) for m in edge):
                faces.append((e, "S%d" % (k + 1)))
    return faces


def nodes_of(model, elset):
    return sorted({m for _, n in model.elements[elset] for m in n})


def plastic_table(args):
    """The demo's Voce curve sigma_y = sigma_0 + Q (1 - exp(-b eps_p)) at steps of 0.001 to 0.1
    (linear interpolation error below 0.005 MPa) and coarser to 1.0, where it is saturated."""
    strains = [0.001 * k for k in range(101)] + [0.1 + 0.02 * k for k in range(1, 46)]
    return [((SCENE["yield"] + SCENE["voce_Q"] * (1 - math.exp(-SCENE["voce_b"] * e))) * MPA, e) for e in strains]


def write_set(out, keyword, name, ids):
    out.write("*%s, %s=%s\n" % (keyword, "NSET" if keyword == "NSET" else "ELSET", name))
    for k in range(0, len(ids), 12):
        out.write(", ".join(str(i) for i in ids[k:k + 12]) + "\n")


def write_surface(out, name, faces):
    out.write("*SURFACE, NAME=%s, TYPE=ELEMENT\n" % name)
    for e, label in faces:
        out.write("%d, %s\n" % (e, label))


def interaction(out, name, args, mu):
    penalty = args.penalty * MPA / MM  # Pa/m -> MPa/mm
    out.write("*SURFACE INTERACTION, NAME=%s\n" % name)
    out.write("*SURFACE BEHAVIOR, PRESSURE-OVERCLOSURE=LINEAR\n")
    # Second value: node-to-surface's tension at large clearance; third: face-to-face's c0, the
    # clearance at which the pressure reaches zero (the linear law is K (overclosure + c0)).
    out.write("%.6g, %.6g, %.6g\n" % (penalty, args.tension * MPA, args.c0 * MM))
    if mu > 0:
        # The demo's stick spring is tau_s / delta_min, tau_s = mu p: a constant slope in CalculiX,
        # matched at the reference pressure.
        out.write("*FRICTION\n%.6g, %.6g\n" % (mu, stick_slope(args, mu)))


def penalty_factor(s, decades):
    """The demo's release factor (LoadProgramme::penalty_scale): (10^(D s) - 1) / (10^D - 1) at
    release progress s from 1 (loaded) to 0."""
    return (10 ** (decades * s) - 1) / (10 ** decades - 1)


def loaded_time(args):
    """Total time at the end of loading: one unit per *STEP (ccx's total time)."""
    return 2.0 if args.stick_pressure_after else 1.0


def release_end_time(args):
    """Total time at the end of the release, one unit per *STEP."""
    return loaded_time(args) + (args.release_steps if args.release == "soften" else 1)


def write_loading(out, args):
    """The punch driven down by --stroke, in increments of at most one nominal step (stroke /
    --steps), the first 1/8 of it. With --stick-pressure-after the stick slopes are matched at
    that pressure from --first-stroke on: ccx does not converge its first increment (bodies
    touching at zero gap) with the stiffer slope, but may once contact has formed."""
    nominal = args.stroke / args.steps
    stages = [args.stroke] if not args.stick_pressure_after else [args.first_stroke, args.stroke]
    start = 0.0
    for k, end in enumerate(stages):
        dt = min(1.0, nominal / (end - start))
        out.write("** Loading: the punch from %.6g to %.6g mm down.\n" % (start * MM, end * MM))
        out.write("*STEP, NLGEOM, INC=%d\n*STATIC\n%.6g, 1., %.6g, %.6g\n" %
                  (100 * args.steps, dt / 8 if k == 0 else dt, dt * 1e-4, dt))
        if k == 1:
            for name, mu in (("STRIP_PAD", args.pad_friction), ("STRIP_PUNCH", args.punch_friction)):
                if mu > 0:
                    out.write("*CHANGE FRICTION, INTERACTION=%s\n*FRICTION\n%.6g, %.6g\n" %
                              (name, mu, stick_slope(args, mu, args.stick_pressure_after)))
        out.write("*BOUNDARY\nPUNCHN, 1, 1, 0.\nPUNCHN, 2, 2, %.9g\n" % (-end * MM))
        # The punch force (N per mm of depth), to hold against the demo's tool_force_y.
        out.write("*NODE PRINT, NSET=MIDLINE\nU\n*NODE PRINT, NSET=PUNCHN, TOTALS=ONLY\nRF\n*END STEP\n")
        start = end


def write_softened_release(out, args):
    """The demo's release: pad and punch held where loading left them, the strip held by its pin,
    friction off, and the penalties of both strip pairs falling geometrically over
    --release-steps, one *STEP each (ccx changes a surface behavior only at a step's start). The
    last step keeps 1e-12 of the penalty, since ccx needs a positive slope: at the strip's
    largest overlap (millimetres) that is below 1e-8 MPa."""
    penalty = args.penalty * MPA / MM
    for k in range(1, args.release_steps + 1):
        factor = max(penalty_factor(1.0 - k / args.release_steps, args.release_decades), 1e-12)
        out.write("** Release %d of %d: penalty factor %.6g\n" % (k, args.release_steps, factor))
        out.write("*STEP, NLGEOM, INC=1000\n*STATIC\n1., 1., 1e-5, 1.\n")
        if k == 1:
            for name in ("STRIP_PAD", "STRIP_PUNCH"):
                out.write("*CHANGE FRICTION, INTERACTION=%s\n*FRICTION\n1e-4, %.6g\n" % (name, stick_slope(args, 1e-4)))
            out.write("*BOUNDARY, FIXED\nPADN, 1, 2\nPIN, 2, 2\n")
        for name in ("STRIP_PAD", "STRIP_PUNCH"):
            out.write("*CHANGE SURFACE BEHAVIOR, INTERACTION=%s\n*SURFACE BEHAVIOR, PRESSURE-OVERCLOSURE=LINEAR\n"
                      "%.6g, %.6g, %.6g\n" % (name, factor * penalty, args.tension * MPA, args.c0 * MM))
        if k < args.release_steps:
            out.write("*END STEP\n")


def write_single_step_release(out, args, pairs):
    """The other releases, each one *STEP (docs/fe-demo-calculix.md, "The release"): the contact
    pairs (slave, master) removed, also the pad and punch elements, or the tools moved away with
    friction on or off; the strip held by its mid-line node on the axis in y."""
    out.write("*STEP, NLGEOM, INC=1000\n*STATIC\n%.6g, 1., 1e-6, %.6g\n" % (args.release_increment, args.release_increment))
    if args.release == "separate-frictionless":
        # The demo's release has friction off: ccx cannot remove a face-to-face pair, so its
        # coefficient goes to 1e-4 (*CHANGE FRICTION) while the tools leave the strip.
        for name, mu in (("STRIP_PAD", args.pad_friction), ("STRIP_PUNCH", args.punch_friction)):
            out.write("*CHANGE FRICTION, INTERACTION=%s\n*FRICTION\n1e-4, %.6g\n" % (name, stick_slope(args, mu)))
    if args.release in ("separate-tools", "separate-frictionless"):
        # The punch goes back up past its start and the container floor down by more than the
        # pad's depth: the tools leave the pinned strip gradually.
        out.write("*BOUNDARY\nPUNCHN, 1, 1, 0.\nPUNCHN, 2, 2, 5.\nFLOOR, 2, 2, -60.\n")
    else:
        out.write("*MODEL CHANGE, TYPE=CONTACT PAIR, REMOVE\n")
        for slave, master in pairs:
            out.write("%s, %s\n" % (slave, master))
    if args.release == "remove-tools":
        # ccx 2.20 keeps generating face-to-face contact elements after the pairs are removed;
        # without the pad and punch elements nothing is left to touch the strip.
        out.write("*MODEL CHANGE, TYPE=ELEMENT, REMOVE\nPAD\nPUNCH\n")
    out.write("*BOUNDARY, FIXED\nPIN, 2, 2\n")


def stick_slope(args, mu, pressure=None):
    """CalculiX's stick slope [MPa/mm]: the demo's tau_s / delta_min with tau_s = mu p is
    pressure-proportional, CalculiX's is a constant, matched at `pressure` (--stick-pressure)."""
    return mu * (pressure or args.stick_pressure) / args.delta_min * MPA / MM


def write_deck(args, out_dir):
    model = Model()
    build_bodies(model, args.mesh)
    t = SCENE["thickness"] * MM
    build_punch(model, SCENE["punch_radius"] * MM, t, args.punch_depth, args.flank_height, args.punch_arc_elements,
                args.punch_flank_elements)
    xy = model.xy
    eps = 1e-6
    strip_nodes, pad_nodes, punch_nodes = (nodes_of(model, s) for s in ("STRIP", "PAD", "PUNCH"))
    midline = sorted((n for n in strip_nodes if abs(xy[n][1] - 0.5 * t) < eps), key=lambda n: xy[n][0])
    pad_width = max(xy[n][0] for n in pad_nodes)
    pad_floor = min(xy[n][1] for n in pad_nodes)
    symmetry = [n for n in strip_nodes + pad_nodes if abs(xy[n][0]) < eps]
    wall = [n for n in pad_nodes if abs(xy[n][0] - pad_width) < eps]
    floor = [n for n in pad_nodes if abs(xy[n][1] - pad_floor) < eps]
    pin = midline[0]  # the mid-line node on the symmetry axis: holds the released strip in y

    path = os.path.join(out_dir, "deck.inp")
    with open(path + ".tmp", "w") as out:
        out.write("** Forming demo, default scene (fe_demo/scenes/strip_bending.prm); mm, N, MPa.\n")
        out.write("** Written by fe_demo/crosscheck/calculix_deck.py %s\n" % " ".join(sys.argv[1:]))
        out.write("*NODE, NSET=NALL\n")
        for n in sorted(xy):
            out.write("%d, %.12g, %.12g\n" % (n, xy[n][0], xy[n][1]))
        element_types = {"STRIP": args.strip_element, "PAD": args.pad_element, "PUNCH": "CPE8"}
        for elset, elements in model.elements.items():
            out.write("*ELEMENT, TYPE=%s, ELSET=%s\n" % (element_types[elset], elset))
            for e, n in elements:
                out.write("%d, %s\n" % (e, ", ".join(str(m) for m in n)))
        write_set(out, "NSET", "MIDLINE", midline)
        write_set(out, "NSET", "SYMMETRY", symmetry)
        write_set(out, "NSET", "WALL", wall)
        write_set(out, "NSET", "FLOOR", floor)
        write_set(out, "NSET", "PUNCHN", punch_nodes)
        write_set(out, "NSET", "PIN", [pin])
        write_set(out, "NSET", "PADN", pad_nodes)
        write_surface(out, "STRIP_TOP", faces_on(model, "STRIP", lambda x, y: abs(y - t) < eps))
        write_surface(out, "STRIP_BOT", faces_on(model, "STRIP", lambda x, y: abs(y) < eps))
        write_surface(out, "PAD_TOP", faces_on(model, "PAD", lambda x, y: abs(y) < eps))
        outer_r = SCENE["punch_radius"] * MM

        def on_punch_surface(x, y):
            if y <= t + outer_r:
                return abs(math.hypot(x, y - t - outer_r) - outer_r) < 1e-6
            return abs(x - outer_r) < eps

        write_surface(out, "PUNCH_SURF", faces_on(model, "PUNCH", on_punch_surface))

        out.write("*MATERIAL, NAME=ALCLAD\n*ELASTIC\n%.6g, %.6g\n*PLASTIC\n" % (SCENE["strip_E"] * MPA, SCENE["strip_nu"]))
        for stress, strain in plastic_table(args):
            out.write("%.8g, %.6g\n" % (stress, strain))
        g, nu = SCENE["pad_G"], SCENE["pad_nu"]
        lam = 2 * g * nu / (1 - 2 * nu)
        bulk = lam + 2 * g / 3
        # CalculiX's NEO HOOKE: W = C10 (I1bar - 3) + (J - 1)^2 / D1, so C10 = G/2, D1 = 2/K.
        out.write("*MATERIAL, NAME=PAD\n*HYPERELASTIC, NEO HOOKE\n%.8g, %.8g\n" % (0.5 * g * MPA, 2 / (bulk * MPA)))
        out.write("*MATERIAL, NAME=TOOL\n*ELASTIC\n2.1e5, 0.3\n")
        for elset, material in (("STRIP", "ALCLAD"), ("PAD", "PAD"), ("PUNCH", "TOOL")):
            out.write("*SOLID SECTION, ELSET=%s, MATERIAL=%s\n1.\n" % (elset, material))

        interaction(out, "STRIP_PAD", args, args.pad_friction)
        interaction(out, "STRIP_PUNCH", args, args.punch_friction)
        interaction(out, "PAD_PUNCH", args, 0.0)
        pairs = [("STRIP_PAD", "STRIP_BOT", "PAD_TOP"), ("STRIP_PUNCH", "STRIP_TOP", "PUNCH_SURF"),
                 ("PAD_PUNCH", "PAD_TOP", "PUNCH_SURF")]
        kind = {"surface": "SURFACE TO SURFACE", "node": "NODE TO SURFACE"}[args.contact]
        for name, slave, master in pairs:
            sliding = ", SMALL SLIDING" if args.contact_pairing == "increment" else ""
            out.write("*CONTACT PAIR, INTERACTION=%s, TYPE=%s%s\n%s, %s\n" % (name, kind, sliding, slave, master))

        out.write("*BOUNDARY\nSYMMETRY, 1, 1\nWALL, 1, 1\nFLOOR, 2, 2\n")
        write_loading(out, args)
        out.write("** Release (%s): the strip held by the symmetry condition and its mid-line node on\n"
                  "** the axis in y.\n" % args.release)
        if args.release == "soften":
            write_softened_release(out, args)
        else:
            write_single_step_release(out, args, [(slave, master) for _, slave, master in pairs])
        out.write("*NODE PRINT, NSET=MIDLINE\nU\n*END STEP\n")
    os.replace(path + ".tmp", path)
    return finish(args, out_dir, path, xy, midline)


def finish(args, out_dir, path, xy, midline):
    """midline.csv and deck.json beside the deck."""
    with open(os.path.join(out_dir, "midline.csv.tmp"), "w") as out:
        out.write("node,X,Y\n")
        for n in midline:
            out.write("%d,%.12g,%.12g\n" % (n, xy[n][0] / MM, xy[n][1] / MM))
    os.replace(os.path.join(out_dir, "midline.csv.tmp"), os.path.join(out_dir, "midline.csv"))
    settings = {k: v for k, v in vars(args).items() if k != "output"}
    settings["loaded_time"] = loaded_time(args)
    settings["release_end_time"] = release_end_time(args)
    with open(os.path.join(out_dir, "deck.json.tmp"), "w") as out:
        json.dump(settings, out, indent=1, sort_keys=True)
    os.replace(os.path.join(out_dir, "deck.json.tmp"), os.path.join(out_dir, "deck.json"))
    return path


def parse(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--output", required=True, help="folder of deck.inp, midline.csv, deck.json")
    p.add_argument("--mesh", default=DEFAULT_MESH, help="gmsh MSH 2.2 of strip (id 1) and pad (id 2) [meshes/strip_bending.msh]")
    p.add_argument("--pad-friction", type=float, default=0.3, help="Coulomb mu of the strip-pad pair [0.3]")
    p.add_argument("--punch-friction", type=float, default=SCENE["punch_friction"],
                   help="Coulomb mu of the punch-strip pair [0.1]")
    p.add_argument("--contact", choices=("surface", "node"), default="surface",
                   help="surface-to-surface (integration points on the slave faces, like the demo) or node-to-surface")
    p.add_argument("--strip-element", choices=("CPE8", "CPE8R"), default="CPE8", help="CPE8: full integration, as the demo")
    p.add_argument("--pad-element", choices=("CPE8", "CPE8R"), default="CPE8R",
                   help="CPE8R: reduced integration against volumetric locking (the demo: mean dilatation)")
    p.add_argument("--penalty", type=float, default=SCENE["penalty"], help="contact penalty [Pa/m] [5e12]")
    p.add_argument("--tension", type=float, default=1e4,
                   help="node-to-surface only: CalculiX's tension at large clearance [Pa] [1e4]")
    p.add_argument("--c0", type=float, default=1e-9,
                   help="surface-to-surface only: clearance at which the contact pressure vanishes [m] [1e-9]")
    p.add_argument("--contact-pairing", choices=("iteration", "increment"), default="increment",
                   help="pair slave points with master faces every iteration or once per increment (SMALL SLIDING; "
                        "ccx 2.20 ignores it for surface-to-surface contact)")
    p.add_argument("--delta-min", type=float, default=SCENE["delta_min"], help="slip of the stick spring [m] [2.5e-6]")
    p.add_argument("--stick-pressure", type=float, default=2e6,
                   help="pressure at which the stick slope mu p / delta_min is matched [Pa] [2e6; at 20e6, the "
                        "scene's mean pressure, the first increment does not converge]")
    p.add_argument("--stick-pressure-after", type=float, default=None,
                   help="match the stick slopes at this pressure [Pa] from --first-stroke on (a second loading step) "
                        "[none: --stick-pressure throughout]")
    p.add_argument("--first-stroke", type=float, default=1e-3,
                   help="with --stick-pressure-after: punch travel of the first loading step [m] [1e-3]")
    p.add_argument("--steps", type=int, default=SCENE["steps"], help="nominal loading increments [112]")
    p.add_argument("--stroke", type=float, default=SCENE["stroke"], help="punch travel [m] [0.028]")
    p.add_argument("--release", choices=("soften", "contact-pairs", "remove-tools", "separate-tools", "separate-frictionless"),
                   default="soften",
                   help="release: soften (the demo's: pad and punch held, friction off, both strip penalties falling "
                        "geometrically over --release-steps steps); remove the contact pairs; also the pad and punch "
                        "elements; move the punch up to 5 mm above its start and the container floor 60 mm down, "
                        "friction on or off [soften]")
    p.add_argument("--release-steps", type=int, default=16, help="soften: steps over which the penalties fall [16, as the demo]")
    p.add_argument("--release-decades", type=float, default=8.0, help="soften: decades the penalties fall [8, as the demo]")
    p.add_argument("--release-increment", type=float, default=0.02, help="first and largest increment of the release [0.02]")
    p.add_argument("--punch-depth", type=float, default=1.0, help="radial depth of the punch layer [mm] [1]")
    p.add_argument("--flank-height", type=float, default=40.0, help="height of the flank above the nose [mm] [40]")
    p.add_argument("--punch-arc-elements", type=int, default=30, help="elements round the nose [30]")
    p.add_argument("--punch-flank-elements", type=int, default=20, help="elements up the flank [20]")
    args = p.parse_args(argv)
    for name in ("penalty", "delta_min", "stick_pressure", "stroke", "release_increment", "punch_depth", "flank_height"):
        if not getattr(args, name) > 0:
            fail("--%s = %r: must be > 0" % (name.replace("_", "-"), getattr(args, name)))
    for name in ("pad_friction", "punch_friction"):
        if not 0 <= getattr(args, name) < 10:
            fail("--%s = %r: valid range [0, 10)" % (name.replace("_", "-"), getattr(args, name)))
    if args.stick_pressure_after is not None and not (args.stick_pressure_after > 0 and 0 < args.first_stroke < args.stroke):
        fail("--stick-pressure-after = %r, --first-stroke = %r: need a pressure > 0 and 0 < first stroke < --stroke"
             % (args.stick_pressure_after, args.first_stroke))
    if args.release_steps < 1 or not args.release_decades > 0:
        fail("--release-steps = %r, --release-decades = %r: need >= 1 and > 0" % (args.release_steps, args.release_decades))
    if args.steps < 1 or args.punch_arc_elements < 2 or args.punch_flank_elements < 1:
        fail("--steps >= 1, --punch-arc-elements >= 2, --punch-flank-elements >= 1 required")
    if not os.path.isfile(args.mesh):
        fail("--mesh = '%s': file does not exist" % args.mesh)
    return args


def main(argv):
    args = parse(argv)
    os.makedirs(args.output, exist_ok=True)
    print(write_deck(args, args.output))


if __name__ == "__main__":
    main(sys.argv[1:])
