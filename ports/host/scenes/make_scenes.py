#!/usr/bin/env python3
"""Generates the environment scenes of docs/environments.md (ports/host/scenes/*.scene).

    python3 ports/host/scenes/make_scenes.py IBRRT [NAME...]

IBRRT is the built `ibrrt` tool: its `optimum` subcommand computes each scene's exact optimum
(and tunes the one free parameter of the Table 1 scenes, by bisection, to the paper's value).
Every scene is deterministic (fixed seeds). Of the two upper bounds, fig9-05's is the exact
optimum of an enclosing polygonal problem (ibrrt optimum --bracket), fig9-10's the best of long
planner runs recorded below (REFERENCE_RUNS), not rerun here.
"""
import itertools
import math
import os
import random
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
OPT = None  # the ibrrt binary, from the command line
OUT = HERE


def fmt(v):
    """A coordinate as the scene file gives it: at most 4 decimals."""
    s = ("%.4f" % v).rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


class Scene:
    def __init__(self, dim, lo, hi, start, goal, robot="point"):
        self.dim, self.lo, self.hi = dim, list(lo), list(hi)
        self.start, self.goal, self.robot = list(start), list(goal), robot
        self.items = []  # text lines
        self.comments = []

    def box(self, c, s):
        self.items.append("box " + " ".join(fmt(v) for v in list(c) + list(s)))

    def box_lohi(self, lo, hi):
        c = [(a + b) / 2 for a, b in zip(lo, hi)]
        s = [b - a for a, b in zip(lo, hi)]
        assert all(v > 0 for v in s), (lo, hi)
        self.box(c, s)

    def raw(self, line):
        self.items.append(line)

    def text(self, optimum=None, kind=None, extra=()):
        out = ["ibrrt-scene 1"]
        out += ["# " + c for c in self.comments]
        if optimum is not None:
            out.append("# optimum %.6f" % optimum)
        if kind:
            out.append("# optimum-kind " + kind)
        out += ["# " + e for e in extra]
        out.append("dim %d" % self.dim)
        out.append("bounds " + " ".join(fmt(v) for v in self.lo + self.hi))
        out.append("robot " + self.robot)
        out.append("start " + " ".join(fmt(v) for v in self.start))
        out.append("goal " + " ".join(fmt(v) for v in self.goal))
        out += self.items
        return "\n".join(out) + "\n"


def optimum(scene, *args):
    """ibrrt optimum on the scene: (value, path points), or (lower, upper) with --bracket."""
    path = os.path.join(OUT, ".probe.scene")
    with open(path, "w") as f:
        f.write(scene.text())
    r = subprocess.run([OPT, "optimum", path, *args], capture_output=True, text=True)
    if r.returncode == 2:
        raise RuntimeError(r.stderr.strip())
    if r.returncode == 1:
        return math.inf, []
    lines = r.stdout.split("\n")
    if args and args[0] == "--bracket":
        t = lines[0].split()
        return float(t[1]), float(t[3])
    pts = [list(map(float, l.split())) for l in lines[1:] if l.strip()]
    return float(lines[0]), pts


def bisect(make, target, a, b, iters=40):
    """The parameter p in [a, b] (4 decimals) at which optimum(make(p)) crosses target."""
    fa = optimum(make(a))[0]
    fb = optimum(make(b))[0]
    assert (fa - target) * (fb - target) <= 0, (fa, fb, target)
    for _ in range(iters):
        m = (a + b) / 2
        fm = optimum(make(m))[0]
        if (fm - target) * (fa - target) <= 0:
            b, fb = m, fm
        else:
            a, fa = m, fm
        if abs(b - a) < 1e-5:
            break
    return round((a + b) / 2, 4)


def write(name, scene, kind="exact", value=None, extra=()):
    """Writes NAME.scene with its '# optimum' lines (computed if value is None)."""
    if value is None:
        value = optimum(scene)[0]
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, name + ".scene"), "w") as f:
        f.write(scene.text(value, kind, extra))
    print("%-28s %s boxes/shapes=%d optimum=%.6f" % (name, kind, len(scene.items), value))
    return value


def rect_minus(lo, hi, holes):
    """Axis-aligned box [lo, hi] (any dim) minus hole boxes, as a list of (lo, hi) boxes
    (grid cells merged greedily along the first axis, then the others)."""
    d = len(lo)
    coords = []
    for i in range(d):
        cs = {lo[i], hi[i]}
        for h in holes:
            cs.add(min(max(h[0][i], lo[i]), hi[i]))
            cs.add(min(max(h[1][i], lo[i]), hi[i]))
        coords.append(sorted(cs))
    shape = [len(c) - 1 for c in coords]
    free = {}
    for idx in itertools.product(*[range(s) for s in shape]):
        mid = [(coords[i][idx[i]] + coords[i][idx[i] + 1]) / 2 for i in range(d)]
        inside = any(all(h[0][i] < mid[i] < h[1][i] for i in range(d)) for h in holes)
        free[idx] = not inside
    used = set()
    out = []
    for idx in itertools.product(*[range(s) for s in shape]):
        if not free[idx] or idx in used:
            continue
        ext = list(idx)
        # grow along each axis in turn
        for ax in range(d):
            while True:
                nxt = ext[ax] + 1
                if nxt >= shape[ax]:
                    break
                ok = True
                for j in itertools.product(*[range(idx[i], ext[i] + 1) if i != ax else [nxt] for i in range(d)]):
                    if not free[j] or j in used:
                        ok = False
                        break
                if not ok:
                    break
                ext[ax] = nxt
        for j in itertools.product(*[range(idx[i], ext[i] + 1) for i in range(d)]):
            used.add(j)
        out.append(([coords[i][idx[i]] for i in range(d)], [coords[i][ext[i] + 1] for i in range(d)]))
    return out


def recursive_division(n, c, t, door, rng, extra_door_prob=0.0):
    """A perfect maze by recursive division on a grid of n[i] cells of side c, walls of
    thickness t on the grid lines, one door (door x door, centred in a cell) per wall
    (a second one with probability extra_door_prob). Returns (boxes, walls)."""
    d = len(n)
    boxes, walls = [], []

    def real(lo, hi):
        rlo = [lo[i] * c + (t / 2 if lo[i] > 0 else 0) for i in range(d)]
        rhi = [hi[i] * c - (t / 2 if hi[i] < n[i] else 0) for i in range(d)]
        return rlo, rhi

    def divide(lo, hi):
        ext = [hi[i] - lo[i] for i in range(d)]
        if max(ext) < 2:
            return
        big = max(ext)
        axes = [i for i in range(d) if ext[i] == big]
        a = rng.choice(axes)
        m = rng.randint(lo[a] + 1, hi[a] - 1)
        rlo, rhi = real(lo, hi)
        wlo, whi = list(rlo), list(rhi)
        wlo[a], whi[a] = m * c - t / 2, m * c + t / 2
        ndoors = 2 if rng.random() < extra_door_prob else 1
        doors = []
        cells_seen = set()
        for _ in range(ndoors):
            cell = tuple(rng.randint(lo[b], hi[b] - 1) if b != a else 0 for b in range(d))
            if cell in cells_seen:
                continue
            cells_seen.add(cell)
            dl, dh = list(wlo), list(whi)
            for b in range(d):
                if b == a:
                    continue
                dl[b] = cell[b] * c + (c - door) / 2
                dh[b] = cell[b] * c + (c + door) / 2
                if door >= c - t:  # a whole cell: at the bounds, up to them (no stub)
                    dl[b] = dl[b] if cell[b] > 0 else 0
                    dh[b] = dh[b] if cell[b] < n[b] - 1 else n[b] * c
            doors.append((dl, dh))
        walls.append((a, m, doors))
        boxes.extend(rect_minus(wlo, whi, doors))
        lo2, hi1 = list(lo), list(hi)
        hi1[a] = m
        lo2[a] = m
        divide(lo, hi1)
        divide(lo2, hi)

    divide([0] * d, list(n))
    return boxes, walls


def wall_with_holes(scene, axis, w0, w1, lo, hi, holes):
    """A wall across `axis` at [w0, w1] spanning the box [lo, hi] in the other axes, with
    rectangular holes given as (lo, hi) in full coordinates (their axis extent ignored)."""
    wlo, whi = list(lo), list(hi)
    wlo[axis], whi[axis] = w0, w1
    hs = []
    for hl, hh in holes:
        hl, hh = list(hl), list(hh)
        hl[axis], hh[axis] = w0, w1
        hs.append((hl, hh))
    for blo, bhi in rect_minus(wlo, whi, hs):
        scene.box_lohi(blo, bhi)

PAPER = "Qureshi & Ayaz 2015"
scenes = {}


def register(name):
    def deco(f):
        scenes[name] = f
        return f
    return deco


# ---- Table 1 -------------------------------------------------------------------------------

CLUTTERED_A = """ibrrt-scene 1
# 2D-Cluttered (A) of Qureshi & Ayaz, as the authors' code defines it.
# optimum 92.4647
# optimum-kind exact
# The scene of builtin:cluttered-a (ports/host/scene/builtin_scenes.cpp), unchanged.
# Table 1, Figures 2 and 3. Paper: 93.1 (the cost its planners reached).
dim 2
bounds -100 -100 100 100
robot point
start -15 -60
goal 25 -75
box 31 -67.5 2 27
box 10 -80 43 2
box 10 -55 43 2
box 20 -65 3 10
box 20 -75 3 10
box 10 -60 3 10
box 10 -70 3 10
box 0 -65 3 10
box 0 -75 3 10
box -10 -60 3 10
box -10 -70 3 10
"""

@register("cluttered-b")
def cluttered_b():
    def make(x):
        rng = random.Random(12)
        boxes, _ = recursive_division([8, 8], 5, 0.8, 4.2, rng)
        s = Scene(2, [0, 0], [40, 40], [x, 12.5], [12.5, 17.5])
        for lo, hi in boxes:
            s.box_lohi(lo, hi)
        return s
    x = bisect(make, 69.4, 12.5, 13.5)
    s = make(x)
    s.comments = ["2D-Cluttered (B) of " + PAPER + " (Table 1, Figures 4 and 5): a maze whose start",
                  "and goal lie close together (5 apart) but are separated by the maze. Paper: 69.4.",
                  "8 x 8 cells of 5, walls 0.8 thick, recursive division (seed 12), point robot."]
    return s


@register("multiple-barriers-3d")
def multiple_barriers():
    XS = (25, 42, 58, 75)
    def make(a):
        rng = random.Random(2)
        s = Scene(3, [0, 0, 0], [100, 100, 100], [50 - a, 50, 50], [50 + a, 50, 50])
        for x in XS:
            holes = []
            while len(holes) < 3:
                w = rng.choice([6, 8, 10]); h = rng.choice([6, 8, 10])
                y = rng.randint(22, 78 - w); z = rng.randint(22, 78 - h)
                c = ([x, y, z], [x, y + w, z + h])
                if any(not (c[1][1] + 4 < o[0][1] or o[1][1] + 4 < c[0][1] or
                            c[1][2] + 4 < o[0][2] or o[1][2] + 4 < c[0][2]) for o in holes):
                    continue
                if abs(y + w / 2 - 50) < 6 and abs(z + h / 2 - 50) < 6:
                    continue
                holes.append(c)
            wall_with_holes(s, 0, x - 1, x + 1, [0, 0, 0], [100, 100, 100], holes)
        return s
    a = bisect(make, 81.9, 30, 40)
    s = make(a)
    s.comments = ["3D-Multiple Barriers of " + PAPER + " (Table 1, Figure 8): four walls across x,",
                  "each with three rectangular holes (6 to 10 wide) off the line from start to goal.",
                  "Paper: 81.9. Point robot; 3^4 = 81 hole combinations."]
    return s


@register("narrow-passages-3d")
def narrow_passages():
    SLABS = ((12, 18, (13, 27)), (27, 33, (27, 15)), (42, 48, (15, 24)))
    def make(a):
        s = Scene(3, [0, 0, 0], [60, 40, 40], [30 - a, 20, 20], [30 + a, 20, 20])
        for x0, x1, (y, z) in SLABS:
            wall_with_holes(s, 0, x0, x1, [0, 0, 0], [60, 40, 40],
                            [([x0, y - 1, z - 1], [x1, y + 1, z + 1])])
        return s
    a = bisect(make, 69.8, 20, 27)
    s = make(a)
    s.comments = ["3D-Narrow Passages of " + PAPER + " (Table 1, Figure 7): three slabs 6 thick,",
                  "each pierced by one 2 x 2 tunnel, the tunnels offset from each other.",
                  "Paper: 69.8. Point robot."]
    return s


@register("maze-3d")
def maze_3d():
    def make(g):
        rng = random.Random(5)
        boxes, _ = recursive_division([4, 4, 4], 25, 2, 10, rng, extra_door_prob=0.15)
        s = Scene(3, [0, 0, 0], [100, 100, 100], [12.5, 12.5, 12.5], [87.5, 87.5, g])
        for lo, hi in boxes:
            s.box_lohi(lo, hi)
        return s
    g = bisect(make, 299.2, 87.5, 95)
    s = make(g)
    s.comments = ["3D-Maze of " + PAPER + " (Table 1, Figure 6): 4 x 4 x 4 cells of 25,",
                  "walls 2 thick with 10 x 10 doors, recursive division (seed 5) with a second",
                  "door in some walls (loops); start and goal in opposite corner cells.",
                  "Paper: 299.2. Point robot."]
    return s



# ---- Figure 9: ten complex cluttered environments -----------------------------------------

@register("fig9-01-maze-2d")
def f01():
    rng = random.Random(7)
    boxes, _ = recursive_division([12, 12], 5, 0.8, 4.2, rng, extra_door_prob=0.1)
    s = Scene(2, [0, 0], [60, 60], [2.5, 2.5], [57.5, 57.5])
    for lo, hi in boxes:
        s.box_lohi(lo, hi)
    s.comments = ["Figure 9 environment 1: a 2D maze, 12 x 12 cells of 5 (recursive division,",
                  "seed 7, a few loops), corner to corner. Point robot."]
    return s


@register("fig9-02-forest-2d")
def f02():
    rng = random.Random(21)
    s = Scene(2, [0, 0], [100, 100], [3, 3], [97, 97])
    placed = []
    while len(placed) < 110:
        x, y = rng.uniform(5, 95), rng.uniform(5, 95)
        r = rng.uniform(2, 5)
        if math.hypot(x - 3, y - 3) < r * 1.5 + 4 or math.hypot(x - 97, y - 97) < r * 1.5 + 4:
            continue
        kind = rng.choice(["box", "obox", "polygon"])
        if kind == "box":
            s.box([x, y], [rng.uniform(2, 2 * r), rng.uniform(2, 2 * r)])
        elif kind == "obox":
            s.raw("obox %s %s %s %s %s" % (fmt(x), fmt(y), fmt(rng.uniform(2, 2.5 * r)),
                                          fmt(rng.uniform(1, r)), fmt(rng.uniform(0, 180))))
        else:
            n = rng.randint(3, 6)
            pts = []
            for k in range(n):
                t = 2 * math.pi * (k + rng.uniform(-0.3, 0.3)) / n
                pts += [x + r * math.cos(t), y + r * math.sin(t)]
            s.raw("polygon %d " % n + " ".join(fmt(v) for v in pts))
        placed.append((x, y, r))
    s.comments = ["Figure 9 environment 2: a 2D forest of 110 random boxes, oriented boxes and",
                  "convex polygons (seed 21), overlapping freely. Point robot."]
    return s


@register("fig9-03-slits-2d")
def f03():
    s = Scene(2, [0, 0], [100, 50], [4, 25], [96, 25])
    rng = random.Random(3)
    for i, x in enumerate((14, 26, 38, 50, 62, 74, 86)):
        y = 8 + 34 * (i % 2) + rng.uniform(-4, 4)
        gap = 0.6
        s.box_lohi([x - 0.5, 0], [x + 0.5, y - gap / 2])
        s.box_lohi([x - 0.5, y + gap / 2], [x + 0.5, 50])
    for x, y, a in ((20, 20, 35), (32, 30, -35), (44, 20, 35), (56, 30, -35), (68, 20, 35),
                    (80, 30, -35)):
        s.raw("obox %s %s 9 1 %s" % (fmt(x), fmt(y), fmt(a)))
    s.comments = ["Figure 9 environment 3: narrow passages in 2D: seven walls, each with one",
                  "slit 0.6 wide, alternating near the bottom and the top, and oblique",
                  "deflectors between them. Point robot."]
    return s


@register("fig9-04-bugtrap-2d")
def f04():
    s = Scene(2, [0, 0], [100, 100], [44, 50], [86, 50])
    # The trap around the start: a square ring [20, 60] x [30, 70], 2 thick, open at the left
    # (y in [46, 54]), with two flaps from the opening's edges to a neck 0.8 wide inside.
    s.box_lohi([20, 30], [60, 32])
    s.box_lohi([20, 68], [60, 70])
    s.box_lohi([58, 32], [60, 68])
    s.box_lohi([20, 32], [22, 46])
    s.box_lohi([20, 54], [22, 68])
    s.raw("polygon 4 21 45.5 36 49.2 36 49.6 21 47.2")
    s.raw("polygon 4 21 54.5 36 50.8 36 50.4 21 52.8")
    # A smaller trap around the goal, open to the right, its mouth narrowed by two teeth.
    s.raw("polygon 4 78 40 94 40 94 41.5 78 41.5")
    s.raw("polygon 4 78 58.5 94 58.5 94 60 78 60")
    s.raw("polygon 4 78 41.5 79.5 41.5 79.5 58.5 78 58.5")
    s.raw("polygon 3 94 41.5 94 48.5 90 41.5")
    s.raw("polygon 3 94 58.5 94 51.5 90 58.5")
    s.comments = ["Figure 9 environment 4: bug traps in 2D. The start sits in a square trap whose",
                  "only way out is a funnel (neck 0.8 wide) on the side away from the goal; the",
                  "goal sits in a smaller trap that opens away from the start. Point robot."]
    return s


@register("fig9-05-discs-2d")
def f05():
    rng = random.Random(5)
    s = Scene(2, [0, 0], [100, 60], [3, 30], [97, 30], robot="sphere 1.5")
    placed = []
    while len(placed) < 40:
        x, y, r = rng.uniform(10, 90), rng.uniform(3, 57), rng.uniform(2, 5)
        if any(math.hypot(x - a, y - b) < r + c + 3.5 for a, b, c in placed):
            continue
        placed.append((x, y, r))
        s.raw("sphere %s %s %s" % (fmt(x), fmt(y), fmt(r)))
    for x, y, dx, dy in ((30, 10, 6, 8), (50, 45, -7, 6), (70, 15, 5, 9), (20, 50, 8, -4),
                         (85, 45, -5, -8)):
        s.raw("capsule %s %s %s %s 1" % (fmt(x), fmt(y), fmt(x + dx), fmt(y + dy)))
    s.comments = ["Figure 9 environment 5: a disc robot (radius 1.5) among 40 discs and five",
                  "capsules (seed 5). No exact method: the optimum is bracketed by polygonal",
                  "inner and outer approximations (ibrrt optimum --bracket --sides 256)."]
    return s


@register("fig9-06-warehouse-2d")
def f06():
    s = Scene(2, [0, 0], [80, 60], [4, 4], [76, 56], robot="box 3 2")
    for col, x in enumerate((10, 34, 58)):
        for row in range(6):
            y = 6 + row * 8.5
            if (row, col) in ((2, 1), (4, 0), (1, 2)):
                continue  # cross aisles
            s.box_lohi([x, y], [x + 20, y + 3])
    for x, y, a in ((22, 11.75, 20), (46, 37.25, -15), (68, 28.75, 10), (28, 45.75, 25),
                    (52, 20.25, -20)):
        s.raw("obox %s %s 5 2.5 %s" % (fmt(x), fmt(y), fmt(a)))
    s.comments = ["Figure 9 environment 6: a warehouse: three blocks of shelves with aisles",
                  "5.5 wide, a few cross aisles, and rotated pallets that leave a gap too narrow",
                  "for the robot in five aisles; a 3 x 2 box robot",
                  "(exact: the obstacles grown by the robot are polygons)."]
    return s


@register("fig9-07-clutter-3d")
def f07():
    rng = random.Random(7)
    B = [0, 0, 0], [100, 100, 100]
    s = Scene(3, B[0], B[1], [8, 50, 50], [92, 50, 50])
    walls = ((30, [([0, 15, 60], [0, 27, 72]), ([0, 62, 20], [0, 74, 32])]),
             (50, [([0, 40, 75], [0, 52, 87]), ([0, 70, 55], [0, 82, 67])]),
             (70, [([0, 20, 30], [0, 32, 42]), ([0, 55, 70], [0, 67, 82])]))
    for x, holes in walls:
        wall_with_holes(s, 0, x - 1, x + 1, B[0], B[1], holes)
    walls_only = Scene(3, B[0], B[1], s.start, s.goal)
    walls_only.items = list(s.items)
    _, path = optimum(walls_only, "--path")
    # Loose boxes inside the compartments, except those the walls-only optimal path meets
    # (with 1 of clearance): they make the scene harder without changing its optimum.
    compartments = ((2, 28), (32, 48), (52, 68), (72, 98))
    def meets(lo, hi):
        for p, q in zip(path, path[1:]):
            for k in range(201):
                t = k / 200
                pt = [p[i] + t * (q[i] - p[i]) for i in range(3)]
                if all(lo[i] - 1 <= pt[i] <= hi[i] + 1 for i in range(3)):
                    return True
        return False
    n = 0
    while n < 60:
        x0, x1 = rng.choice(compartments)
        size = [rng.uniform(3, 9) for _ in range(3)]
        lo = [rng.uniform(x0, x1 - size[0]), rng.uniform(2, 98 - size[1]),
              rng.uniform(2, 98 - size[2])]
        hi = [lo[i] + size[i] for i in range(3)]
        lo = [round(v, 2) for v in lo]; hi = [round(v, 2) for v in hi]
        if meets(lo, hi):
            continue
        if all(lo[i] - 2 <= s.start[i] <= hi[i] + 2 for i in range(3)) or \
           all(lo[i] - 2 <= s.goal[i] <= hi[i] + 2 for i in range(3)):
            continue
        s.box_lohi(lo, hi)
        n += 1
    s.comments = ["Figure 9 environment 7: clutter in 3D: three walls with two holes each and",
                  "60 floating boxes in the compartments between them (seed 7), kept off the",
                  "shortest path through the walls so that it stays the optimum. Point robot."]
    return s


@register("fig9-08-bugtrap-3d")
def f08():
    B = [0, 0, 0], [100, 100, 100]
    s = Scene(3, B[0], B[1], [20, 50, 50], [80, 50, 50])
    # Main wall x in [30, 32], one hole near a far corner.
    wall_with_holes(s, 0, 30, 32, B[0], B[1], [([0, 80, 80], [0, 92, 92])])
    # The room [10, 30] x [40, 60] x [40, 60] around the start, carved out of x < 30 by walls
    # that each span their chamber: y-walls, then z-walls, then the back wall with the exit.
    wall_with_holes(s, 1, 38, 40, [0, 0, 0], [30, 100, 100], [([10, 0, 5], [20, 0, 15])])
    wall_with_holes(s, 1, 60, 62, [0, 40, 0], [30, 100, 100], [([10, 0, 85], [20, 0, 95])])
    wall_with_holes(s, 2, 38, 40, [0, 40, 0], [30, 60, 100], [([2, 42, 0], [6, 46, 0])])
    wall_with_holes(s, 2, 60, 62, [0, 40, 40], [30, 60, 100], [([2, 54, 0], [6, 58, 0])])
    wall_with_holes(s, 0, 8, 10, [0, 40, 40], [30, 60, 60], [([0, 49, 49], [0, 51, 51])])
    s.comments = ["Figure 9 environment 8: a bug trap in 3D. The start sits in a closed room",
                  "whose only exit is a 2 x 2 hole in its back wall, facing away from the goal;",
                  "behind it, small shafts lead out, and the main wall has its hole in a far",
                  "corner. Point robot."]
    return s


@register("fig9-09-building-3d")
def f09():
    B = [0, 0, 0], [60, 40, 30]
    s = Scene(3, B[0], B[1], [5, 5, 3], [55, 35, 23], robot="box 2 2 4")
    # Floors at z in [9, 10] and [19, 20], stairwells 7 x 7 at alternating ends.
    wall_with_holes(s, 2, 9, 10, B[0], B[1], [([50, 30, 0], [57, 37, 0])])
    wall_with_holes(s, 2, 19, 20, [0, 0, 10], [60, 40, 30], [([3, 3, 0], [10, 10, 0])])
    # Each storey: partition walls across x with doors 5 wide and 7 high.
    storeys = (((0, 9), ((20, 30), (40, 5))), ((10, 19), ((20, 5), (40, 30))),
               ((20, 30), ((20, 30), (40, 8))))
    for (z0, z1), parts in storeys:
        lo_x = 0
        for x, door_y in parts:
            wall_with_holes(s, 0, x - 0.5, x + 0.5, [lo_x, 0, z0], [60, 40, z1],
                            [([0, door_y, z0], [0, door_y + 5, z0 + 7])])
            lo_x = x + 0.5
    s.comments = ["Figure 9 environment 9: a three-storey building: floors with stairwells at",
                  "alternating ends, two partition walls per storey with doors 5 x 7. A box",
                  "robot 2 x 2 x 4 (exact: the boxes grown by the robot are boxes)."]
    return s


@register("fig9-10-spheres-3d")
def f10():
    B = [0, 0, 0], [80, 50, 50]
    s = Scene(3, B[0], B[1], [5, 25, 25], [75, 25, 25], robot="sphere 1.5")
    walls = ((20, [([0, 6, 30], [0, 14, 38]), ([0, 33, 8], [0, 41, 16])]),
             (40, [([0, 21, 38], [0, 29, 46]), ([0, 38, 26], [0, 46, 34])]),
             (60, [([0, 8, 8], [0, 16, 16]), ([0, 30, 30], [0, 38, 38])]))
    for x, holes in walls:
        wall_with_holes(s, 0, x - 1, x + 1, B[0], B[1], holes)
    s.comments = ["Figure 9 environment 10: a sphere robot (radius 1.5) through three walls with",
                  "two 8 x 8 holes each. No exact method: bracketed by the inscribed and the",
                  "circumscribed cube robots (exact), the upper bound from planner runs."]
    return s

# Planner runs behind the upper bounds: the best cost of IB-RRT* over seeds 1-4, each
#   ibrrt plan ports/host/scenes/NAME.scene --iterations 200000 --seed S
# with plan's defaults (tuned, path optimisation on; 2026-12-21), seeds 1-4: 85.546691,
# 85.748260, 85.673447, 86.324321. Before path optimisation, 2,000,000 iterations each gave
# 86.623965, 86.321363, 86.436173, 86.580481.
REFERENCE_RUNS = {"fig9-10-spheres-3d": 85.546691}

UPPER_BOUNDS = {"fig9-05-discs-2d": 1024, "fig9-10-spheres-3d": 0}  # name: polygon sides


def write_upper_bound(name, scene):
    sides = UPPER_BOUNDS[name]
    if sides:
        lo, hi = optimum(scene, "--bracket", "--sides", str(sides))
        extra = ["optimum-bracket %.6f %.6f (ibrrt optimum --bracket --sides %d: the exact optima"
                 % (lo, hi, sides),
                 "  with discs, capsules and the robot as inscribed and circumscribed polygons)"]
        value = hi
    else:
        lo, hi = optimum(scene, "--bracket")
        run = REFERENCE_RUNS[name]
        assert lo <= run, (lo, run)
        value = min(run, hi)
        extra = ["optimum-bracket %.6f %.6f (ibrrt optimum --bracket: the exact optima with the"
                 % (lo, hi),
                 "  robot as its inscribed and its circumscribed cube); the value is the best of",
                 "  ibrrt plan --iterations 200000 --seed 1..4 (IB-RRT*, tuned)"]
    return write(name, scene, "upper-bound", value, extra)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    OPT = sys.argv[1]
    only = sys.argv[2:]
    if not only or "cluttered-a" in only:
        with open(os.path.join(OUT, "cluttered-a.scene"), "w") as f:
            f.write(CLUTTERED_A)
        print("%-28s exact (builtin:cluttered-a)" % "cluttered-a")
    for name, f in scenes.items():
        if only and name not in only:
            continue
        if name in UPPER_BOUNDS:
            write_upper_bound(name, f())
        else:
            write(name, f())
    probe = os.path.join(OUT, ".probe.scene")
    if os.path.exists(probe):
        os.remove(probe)
