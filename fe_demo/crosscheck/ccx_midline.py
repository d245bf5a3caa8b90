#!/usr/bin/env python3
"""The strip mid-line of a CalculiX run in the demo's profile format (docs/fe-demo-calculix.md).

Reads DIR/midline.csv (node ids and reference coordinates, written by calculix_deck.py) and the
*NODE PRINT blocks of DIR/deck.dat (displacements of the mid-line nodes, mm), and writes
DIR/profile_loaded.csv (the last block of the loading, total time loaded_time of deck.json) and
DIR/profile_springback.csv (the end of the release, total time release_end_time of deck.json): "x,y", metres, the nodes in
the order of their reference x, as the demo writes its own (fe_demo/solver/src/output.cpp).

    python3 fe_demo/crosscheck/ccx_midline.py DIR
"""
import json
import os
import re
import sys

HEADER = re.compile(r"displacements \(vx,vy,vz\) for set MIDLINE and time\s+(\S+)")


def read_midline(path):
    with open(path) as f:
        rows = [line.strip().split(",") for line in f][1:]
    return [(int(n), float(x), float(y)) for n, x, y in rows]


def read_blocks(path):
    """[(total time, {node: (ux, uy)})] in the order printed; displacements in mm."""
    blocks = []
    with open(path) as f:
        for line in f:
            m = HEADER.search(line)
            if m:
                blocks.append((float(m.group(1)), {}))
                continue
            fields = line.split()
            if blocks and len(fields) == 4 and fields[0].isdigit():
                blocks[-1][1][int(fields[0])] = (float(fields[1]), float(fields[2]))
    return blocks


def last_block_until(blocks, time):
    chosen = None
    for t, u in blocks:
        if t <= time * (1 + 1e-9):
            chosen = (t, u)
    return chosen


def write_profile(path, midline, displacements):
    with open(path + ".tmp", "w") as out:
        out.write("x,y\n")
        for n, x, y in midline:
            ux, uy = displacements[n]
            out.write("%.12g,%.12g\n" % (x + ux * 1e-3, y + uy * 1e-3))
    os.replace(path + ".tmp", path)


def extract(run_dir):
    """Writes the profiles of the states the run reached; returns {state: total time or None}."""
    midline = read_midline(os.path.join(run_dir, "midline.csv"))
    blocks = read_blocks(os.path.join(run_dir, "deck.dat"))
    settings = os.path.join(run_dir, "deck.json")
    # A deck written before the multi-step release ends its release at total time 2.
    times = {}
    if os.path.exists(settings):
        with open(settings) as f:
            times = json.load(f)
    reached = {}
    for name, time in (("loaded", times.get("loaded_time", 1.0)), ("springback", times.get("release_end_time", 2.0))):
        block = last_block_until(blocks, time)
        if block is None or abs(block[0] - time) > 1e-6 or any(n not in block[1] for n, _, _ in midline):
            reached[name] = None  # the run did not get there
            continue
        write_profile(os.path.join(run_dir, "profile_%s.csv" % name), midline, block[1])
        reached[name] = time
    return reached


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: ccx_midline.py DIR")
    print(extract(sys.argv[1]))
